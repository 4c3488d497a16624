# A parameter grid: condition 1 at three learning rates around the default, two seeds each
# (6 runs). `hebbsim report` draws the success per learning rate as a heat map.
sweep: eta_grid
seeds: 2
first_seed: 1000
studies:
  condition1:
    experiment: condition1.yaml
    demos_from: condition1   # every learning rate learns from the first one's demonstrations
    conditions:
      condition1: {phase: test, label: "d=40 mm, no hypothesis, 4 s", paper: 0.925}
grid:
  plugins.network.params.eta: [0.001, 0.002, 0.004]   # the default is 0.002; stable below ~0.01
