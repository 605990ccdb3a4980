scene: block.yaml
axes:
  - key: phenomena.0.restitution
    values: []
