# A label with a line break and a '|': one table row all the same, and an escape sequence.
sweep: label_newline
seeds: 1
first_seed: 1000
studies:
  small:
    experiment: ../experiments/good.yaml
    conditions:
      tested: {phase: test, label: "two\nlines | and \e[31mred"}
