scene: block.yaml
axes:
  - key: tmie.end
    values: [0.1]
