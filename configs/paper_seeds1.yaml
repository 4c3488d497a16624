# The paper's sweep on twenty tuning seeds (1-20): the baseline of the diagnostics that need
# every condition (configs/diagnostics_repeatable.yaml). Not a reported block.
#   hebbsim sweep configs/paper_seeds1.yaml --jobs 2 --out out/paper_seeds1
extends: paper.yaml
sweep: paper_seeds1
seeds: 20
first_seed: 1
