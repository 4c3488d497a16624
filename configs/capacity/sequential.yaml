# Storage capacity, sequential (paper §VI's open question): one network pair learns the four
# tasks of layout.yaml one after the other, 20 demonstrations each, and after each added task
# is tested on every task learned so far, 8 attempts per task (the forgetting curves). The
# order is not the geometric one: each added task lies beside one already learned.
extends: layout.yaml
experiment: capacity_sequential
phases:
  train: {attempts: 0}   # layout.yaml's interleaved phases: unused here
  test: {attempts: 0}
  train_1: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t4]}}
  test_1: {attempts: 8, takeover_s: 4, hypothesis: true, variants: {pushing: [t4]}}
  train_2: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t1]}}
  test_2: {attempts: 16, takeover_s: 4, hypothesis: true, variants: {pushing: [t4, t1]}}
  train_3: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t3]}}
  test_3: {attempts: 24, takeover_s: 4, hypothesis: true, variants: {pushing: [t4, t1, t3]}}
  train_4: {attempts: 20, learn: true, hypothesis: true, variants: {pushing: [t2]}}
  test_4: {attempts: 32, takeover_s: 4, hypothesis: true, variants: {pushing: [t4, t1, t3, t2]}}
