time:
  end: 0.1
solids:
  - name: loop
    shape: &s {type: union, of: [*s]}
    spacing: 0.01
