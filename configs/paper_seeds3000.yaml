# The paper's table on a second block of seeds (3000-3004), never used for tuning or looked
# at before this sweep: does the pattern of seeds 1000-1004 hold on other seeds?
#   hebbsim sweep configs/paper_seeds3000.yaml --jobs 2 --out out/paper3000
extends: paper.yaml
sweep: paper_seeds3000
first_seed: 3000
seeds: 5
