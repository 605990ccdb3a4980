# Four members: two restitutions times two end times linked with their output intervals.
scene: block.yaml
member_folder: "e{restitution}_t{end}"
axes:
  - key: phenomena.0.restitution
    name: restitution
    values: [0.5, 0.9]
  - key: time.end
    name: end
    from: 0.1
    to: 0.2
    count: 2
    link: duration
  - key: time.output_interval
    name: output_interval
    values: [0.05, 0.1]
    link: duration
resources:
  jobs: 2
