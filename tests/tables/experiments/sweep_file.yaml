# A sweep file handed to validate or run: it has studies, not an experiment.
sweep: not_an_experiment
seeds: 1
studies:
  one:
    experiment: good.yaml
    conditions:
      c1: {phase: test}
