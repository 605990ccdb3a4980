"""solvo's ParaView filters (a ParaView Python plugin, ParaView 5.11): docs/analysis.md.

Load it with Tools > Manage Plugins > Load New (this file), or in pvpython:

    LoadPlugin("<prefix>/share/solvo/paraview/solvo_filters.py", ns=globals())

Filters (Filters > solvo), applied to a run opened from its folder (particles.xdmf or
particles.pvd; the folder's particles.h5 gives the metadata):

- Select phase: the particles of one phase, by name (fluid, boundary or wall, solid, bubble,
  sediment, dissolved), from the run's phase_values.
- Excitation ratio: E_s / E0 of each solid particle, a point array for colouring.
- Remaining solid: a table over time of each solid's particles left and volume fraction.
- Surge front: the dam-break front position over time (the validation report's rule).

The measures are those of the solvo_analysis package (python/ of the repository, installed
beside this file), so both give the same numbers. Errors go to the output window.
"""
import inspect
import os
import sys

# ParaView 5.11's paraview.detail.pythonalgorithm imports inspect.getargspec, which Python
# 3.11 removed (Debian 12 ships both). The decorators below need it; the plugin loader
# imports that module before this file runs, so docs/analysis.md gives the line to run first.
if not hasattr(inspect, "getargspec"):
    inspect.getargspec = inspect.getfullargspec

import numpy as np
from paraview.util.vtkAlgorithm import VTKPythonAlgorithmBase, smdomain, smhint, smproperty, smproxy
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataObject, vtkPolyData, vtkTable

_here = os.path.dirname(os.path.abspath(__file__))
# The package beside this file (cmake --install: share/solvo/python; the source tree:
# python/) comes first, so the plugin uses the version it was installed with; else one that
# pip installed.
_beside = os.path.normpath(os.path.join(_here, "..", "python"))
if os.path.isdir(os.path.join(_beside, "solvo_analysis")) and _beside not in sys.path:
    sys.path.insert(0, _beside)
try:
    import solvo_analysis as sa  # noqa: E402
except ImportError as e:
    raise ImportError(f"solvo_filters.py: cannot import solvo_analysis ({e}); it should lie in "
                      f"{_beside}, and ParaView's Python needs h5py and numpy (Debian: "
                      f"python3-h5py, python3-numpy)") from None


def _documented(cls):
    """Gives the filter CLS its docstring as help text (the properties panel's "?") and its
    short_help as the tooltip."""
    from xml.sax.saxutils import escape, quoteattr

    text = " ".join(cls.__doc__.split())
    short = cls.short_help
    return smproperty.xml(f"<Documentation long_help={quoteattr(short)} "
                          f"short_help={quoteattr(short)}>{escape(text)}</Documentation>")(cls)


def _error(algorithm, message):
    """Shows MESSAGE in ParaView's output window (stderr in pvpython)."""
    vtkOutputWindow.GetInstance().DisplayErrorText(f"solvo: {algorithm.__class__.__name__}: {message}\n")


def _file_of(alg):
    """The file name ALG reads, or None: from the ParaView proxy whose algorithm ALG is (the
    VTK readers' own FileName is not wrapped for Python in every build), else ALG's own
    GetFileName."""
    try:
        from paraview import servermanager

        address = alg.GetAddressAsString("vtkObject")
        for proxy in servermanager.ProxyManager().GetProxiesInGroup("sources").values():
            try:
                same = proxy.GetClientSideObject().GetAddressAsString("vtkObject") == address
            except Exception:
                continue
            prop = proxy.GetProperty("FileName") if same else None
            if prop is not None and prop.SMProperty.GetNumberOfElements() > 0:
                value = prop.SMProperty.GetElement(0)
                if value:
                    return str(value)
    except Exception:
        pass
    getter = getattr(alg, "GetFileName", None)
    try:
        return getter() if getter else None
    except TypeError:
        return None


def _run_file(algorithm):
    """The file the pipeline above ALGORITHM was read from (the first upstream algorithm that
    reads a file)."""
    alg = algorithm
    for _ in range(64):
        if alg is not algorithm:
            name = _file_of(alg)
            if name:
                return os.path.abspath(name)
        if alg.GetNumberOfInputPorts() == 0 or alg.GetNumberOfInputConnections(0) == 0:
            break
        alg = alg.GetInputAlgorithm(0, 0)
    raise sa.NotARunError("the pipeline has no reader with a file name above this filter: "
                          "open the run's particles.xdmf or particles.pvd first")


def _open_run(algorithm):
    """solvo_analysis.Run of the file the input was read from (an .xdmf: its .h5; a .pvd:
    the particles.h5 of its folder)."""
    return sa.open_run(_run_file(algorithm))


def _leaf(data):
    """The first non-empty dataset of DATA (solvo's readers give one grid, Xdmf3 in a
    multiblock)."""
    if data is not None and data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            block = it.GetCurrentDataObject()
            if block is not None and block.IsA("vtkDataSet"):
                return block
            it.GoToNextItem()
        return None
    return data


def _points(ds, mask):
    """vtkPolyData of the points of DS where MASK, with every point array, one vertex each."""
    wrapped = dsa.WrapDataObject(ds)
    out = vtkPolyData()
    pts = np.ascontiguousarray(np.asarray(wrapped.Points)[mask])
    p = vtkPoints()
    p.SetData(numpy_support.numpy_to_vtk(pts, deep=1))
    out.SetPoints(p)
    n = int(mask.sum())
    cells = vtkCellArray()
    offsets = numpy_support.numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=1)
    conn = numpy_support.numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=1)
    cells.SetData(offsets, conn)
    out.SetVerts(cells)
    wrapped_out = dsa.WrapDataObject(out)
    for name in wrapped.PointData.keys():
        wrapped_out.PointData.append(np.ascontiguousarray(np.asarray(wrapped.PointData[name])[mask]), name)
    for i in range(ds.GetFieldData().GetNumberOfArrays()):
        out.GetFieldData().AddArray(ds.GetFieldData().GetAbstractArray(i))
    return out


def _phase(ds):
    arr = ds.GetPointData().GetArray("phase")
    if arr is None:
        raise sa.LayoutError("the input has no point array 'phase' (write it: leave the "
                             "writer's `fields` out or add phase to it)")
    return numpy_support.vtk_to_numpy(arr)


def _table(columns, units, run):
    """vtkTable of COLUMNS (name -> 1-D array), in order; field data: units ("name: unit")
    and the run's scene text."""
    table = vtkTable()
    for name, values in columns.items():
        arr = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=1)
        arr.SetName(name)
        table.AddColumn(arr)
    for field, texts in (("units", [f"{n}: {u}" for n, u in units.items()]), ("scene", [run.scene])):
        arr = vtkStringArray()
        arr.SetName(field)
        for t in texts:
            arr.InsertNextValue(t)
        table.GetFieldData().AddArray(arr)
    return table


class _SolvoFilter(VTKPythonAlgorithmBase):
    """Shared plumbing: one input, errors to the output window instead of exceptions."""

    def __init__(self, output_type):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, nOutputPorts=1, outputType=output_type)

    def FillInputPortInformation(self, port, info):
        info.Set(self.INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject")
        return 1

    def RequestData(self, request, inInfo, outInfo):
        try:
            self.compute(vtkDataObject.GetData(inInfo[0], 0), vtkDataObject.GetData(outInfo, 0))
        except sa.SolvoError as e:
            _error(self, str(e))
        except Exception as e:  # a bug here must not take ParaView down
            _error(self, f"{type(e).__name__}: {e}")
        return 1


@smproxy.filter(name="SolvoSelectPhase", label="Solvo Select Phase")
@smhint.xml('<ShowInMenu category="solvo" />')
@smdomain.datatype(dataTypes=["vtkDataSet", "vtkCompositeDataSet"], composite_data_supported=True)
@smproperty.input(name="Input", port_index=0)
@_documented
class SelectPhase(_SolvoFilter):
    """The particles of one phase of a solvo run, by name: fluid, boundary (or wall), solid,
    bubble, sediment (the names of the run's phase_values attribute) or dissolved (fluid that
    was solid). Output: the points with all their arrays."""

    short_help = ("The particles of one phase, by name (fluid, boundary, solid, bubble, sediment, "
                  "dissolved).")

    def __init__(self):
        _SolvoFilter.__init__(self, "vtkPolyData")
        self._name = "solid"

    @smproperty.stringvector(name="Phase", default_values="solid")
    @smdomain.xml("""<StringListDomain name="list"><String value="fluid"/><String value="boundary"/>
        <String value="solid"/><String value="bubble"/><String value="sediment"/>
        <String value="dissolved"/></StringListDomain>""")
    @smdomain.xml("""<Documentation>Phase name: fluid, boundary (wall), solid, bubble, sediment, or
        dissolved (fluid particles that were solid). The numbers come from the run's
        particles.h5 (phase_values).</Documentation>""")
    def SetPhase(self, name):
        if name != self._name:
            self._name = name
            self.Modified()

    def compute(self, data, output):
        ds = _leaf(data)
        if ds is None:
            raise sa.LayoutError("the input holds no dataset")
        with _open_run(self) as run:
            name = sa.run.ALIASES.get(self._name, self._name)
            phase = _phase(ds)
            if name == "dissolved":
                arr = ds.GetPointData().GetArray("dissolved_at")
                if arr is None:
                    raise sa.LayoutError(f"{run.path}: the input has no point array 'dissolved_at' "
                                         "(a run with the dissolution plugin writes it)")
                mask = (phase == run.phase_value("fluid")) & (numpy_support.vtk_to_numpy(arr) >= 0)
            else:
                mask = phase == run.phase_value(self._name)
        output.ShallowCopy(_points(ds, mask))


@smproxy.filter(name="SolvoExcitationRatio", label="Solvo Excitation Ratio")
@smhint.xml('<ShowInMenu category="solvo" />')
@smdomain.datatype(dataTypes=["vtkDataSet", "vtkCompositeDataSet"], composite_data_supported=True)
@smproperty.input(name="Input", port_index=0)
@_documented
class ExcitationRatio(_SolvoFilter):
    """Adds the point array excitation_ratio = E_s / E0 (Eq. 2's excitation over the
    activation energy) to every solid particle of a solvo run, NaN elsewhere: 1 is where an
    exposed particle detaches. Needs the columns excitation and activation_energy."""

    short_help = "E_s / E0 of every solid particle, as the point array excitation_ratio."

    def __init__(self):
        _SolvoFilter.__init__(self, "vtkPolyData")

    def compute(self, data, output):
        ds = _leaf(data)
        if ds is None:
            raise sa.LayoutError("the input holds no dataset")
        with _open_run(self) as run:
            solid_value = run.phase_value("solid")
            path = run.path
        arrays = {}
        for name in ("excitation", "activation_energy"):
            arr = ds.GetPointData().GetArray(name)
            if arr is None:
                raise sa.LayoutError(f"{path}: the input has no point array '{name}' (a run with "
                                     "the dissolution plugin writes it; older runs have no "
                                     "activation_energy)")
            arrays[name] = numpy_support.vtk_to_numpy(arr).astype(np.float64)
        phase = _phase(ds)
        e0 = arrays["activation_energy"]
        ok = (phase == solid_value) & (e0 > 0) & np.isfinite(e0)
        ratio = np.full(len(phase), np.nan)
        ratio[ok] = arrays["excitation"][ok] / e0[ok]
        out = _points(ds, np.ones(len(phase), bool))
        dsa.WrapDataObject(out).PointData.append(ratio, "excitation_ratio")
        output.ShallowCopy(out)


class _TimeTable(_SolvoFilter):
    """A table over the run's times: it does not change with the animation time."""

    def __init__(self):
        _SolvoFilter.__init__(self, "vtkTable")

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp

        info.Remove(sddp.TIME_STEPS())
        info.Remove(sddp.TIME_RANGE())
        return 1


@smproxy.filter(name="SolvoRemainingSolid", label="Solvo Remaining Solid")
@smhint.xml('<ShowInMenu category="solvo" />')
@smhint.xml('<View type="XYChartView" />')
@smdomain.datatype(dataTypes=["vtkDataObject"])
@smproperty.input(name="Input", port_index=0)
@_documented
class RemainingSolid(_TimeTable):
    """A table over time of each solid's remaining particles (NAME_particles) and volume
    fraction (NAME_fraction), counted by particle id from the run's particles.h5, for a line
    chart. Group by: solid (the scene's solids, as dissolution.csv) or body."""

    short_help = "A table over time of each solid's particles left and remaining volume fraction."

    def __init__(self):
        _TimeTable.__init__(self)
        self._by = 0

    @smproperty.xml("""<IntVectorProperty name="GroupBy" command="SetGroupBy"
        number_of_elements="1" default_values="0"><EnumerationDomain name="enum">
        <Entry value="0" text="solid"/><Entry value="1" text="body"/></EnumerationDomain>
        <Documentation>Group the solid particles by scene solid (origin) or by rigid body
        (body).</Documentation></IntVectorProperty>""")
    def SetGroupBy(self, by):
        if by != self._by:
            self._by = by
            self.Modified()

    def compute(self, data, output):
        with _open_run(self) as run:
            left = sa.remaining_solid(run, by=("solid", "body")[self._by])
            columns, units = {"time": left.times}, {"time": "s"}
            for k, name in enumerate(left.names):
                columns[f"{name}_particles"] = left.particles[:, k]
                columns[f"{name}_fraction"] = left.fraction[:, k]
                units[f"{name}_particles"] = units[f"{name}_fraction"] = "1"
            output.ShallowCopy(_table(columns, units, run))


@smproxy.filter(name="SolvoSurgeFront", label="Solvo Surge Front")
@smhint.xml('<ShowInMenu category="solvo" />')
@smhint.xml('<View type="XYChartView" />')
@smdomain.datatype(dataTypes=["vtkDataObject"])
@smproperty.input(name="Input", port_index=0)
@_documented
class SurgeFront(_TimeTable):
    """The surge front of a dam break over time (table: time, front, toe), by the validation
    report's rule: the largest x of a fluid particle with at least 4 fluid neighbours within
    two spacings, plus half a spacing. Spacing 0: from the run (twice the smallest fluid x at
    t = 0)."""

    short_help = "A table over time of the dam-break surge front (the validation report's rule)."

    def __init__(self):
        _TimeTable.__init__(self)
        self._spacing = 0.0

    @smproperty.doublevector(name="Spacing", default_values=0.0)
    @smdomain.xml("<Documentation>Fluid particle spacing (m); 0: from the run.</Documentation>")
    def SetSpacing(self, d):
        if d != self._spacing:
            self._spacing = d
            self.Modified()

    def compute(self, data, output):
        with _open_run(self) as run:
            front = sa.surge_front(run, spacing=self._spacing or None)
            unit = run.units.get("position", "m")
            output.ShallowCopy(_table({"time": front.times, "front": front.front, "toe": front.toe},
                                      {"time": "s", "front": unit, "toe": unit}, run))
