sweep: x
studies:
  a:
    experimnt: y.yaml
