sites:
  - id: 1
