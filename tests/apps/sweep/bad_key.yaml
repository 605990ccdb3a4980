scene: block.yaml
axes:
  - key: phenomena.0.restitution
    values: [0.5]
  - key: phenomena.0.restitutoin
    values: [0.5, 0.9]
