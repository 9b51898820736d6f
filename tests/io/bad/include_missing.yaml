include:
  - base/does-not-exist.yaml
