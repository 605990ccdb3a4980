# Fluid around a fixed sphere sampled with 8 538 or 22 274 particles, settled 0.3 s in still water:
# usage: python3 analyse.py FOLDER (with FOLDER/n8538 and FOLDER/n22274 from
#   solvo run scene.yaml --set solids.0.count=N --out FOLDER/nN)
import sys
import h5py, numpy as np
from scipy.spatial import cKDTree
h=0.0072; c=np.array([0.0612,0.05,0.0612]); R=0.03
def poly6(r2):
    return np.where(r2<h*h,(h*h-r2)**3,0)*315/(64*np.pi*h**9)
for n in (8538,22274):
    f=h5py.File(f"{sys.argv[1]}/n{n}/particles.h5","r"); k=sorted(x for x in f if x.startswith("step_"))[-1]; s=f[k]
    x=s["position"][()]; ph=s["phase"][()]; m=s["mass"][()]; rho=s["density"][()]
    ds=(4/3*np.pi*R**3/n)**(1/3)
    phases=np.unique(ph); 
    fl=np.where(ph==0)[0]
    solid=np.where(ph==np.max(phases))[0]
    xs=x[solid]; dep=R-np.linalg.norm(xs-c,axis=1)
    t=cKDTree(x[fl])
    # fluid weight w = sum m/rho W at each solid particle (Eq. 2 without the velocity)
    w=np.zeros(len(solid))
    for a,i in enumerate(solid):
        idx=t.query_ball_point(x[i],h)
        if idx: 
            j=fl[idx]; r2=((x[j]-x[i])**2).sum(1); w[a]=(m[j]/rho[j]*poly6(r2)).sum()
    # nearest fluid distance to the sphere surface
    rf=np.linalg.norm(x[fl]-c,axis=1)-R
    near=rf[(rf<0.01)]
    print(n,"phases",phases,"ds %.2fmm"%(ds*1e3),"closest fluid to surface: min %.2f mm, 1st pct %.2f mm, 5th pct %.2f"%(1e3*near.min(),1e3*np.percentile(near,1),1e3*np.percentile(near,5)))
    for lo,hi in ((0,1),(1,2),(2,3)):
        mm=(dep>=lo*ds)&(dep<hi*ds)
        print("   depth %d-%d ds (%.1f-%.1f mm): n=%d, fluid weight mean %.4f"%(lo,hi,lo*ds*1e3,hi*ds*1e3,mm.sum(),w[mm].mean()))
    for lo,hi in ((0,1),(1,2),(2,3),(3,4),(4,5)):
        mm=(dep>=lo*1e-3)&(dep<hi*1e-3)
        print("   depth %d-%d mm: n=%d, fluid weight mean %.4f"%(lo,hi,mm.sum(),w[mm].mean()))
    # radial distribution of fluid density near surface
    for lo in np.arange(0,5,0.5):
        mm=(rf>=lo*1e-3)&(rf<(lo+0.5)*1e-3)
        shell=4*np.pi*(R+lo*1e-3)**2*0.5e-3
        print("   fluid at %.1f-%.1f mm outside: number density %.2f per d_f^3"%(lo,lo+0.5,mm.sum()/shell*0.0036**3), end="\n" if lo>=4.5 else ";")
