scene: block.yaml
member_folder: "restitution"
axes:
  - key: phenomena.0.restitution
    name: restitution
    values: [0.5, 0.9]
