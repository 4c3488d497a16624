# A sweep without a study: nothing to run, said so.
sweep: empty
seeds: 1
studies: {}
