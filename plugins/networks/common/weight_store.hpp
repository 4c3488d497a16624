// The weights W[afferent j][efferent i] and their bookkeeping. Three buffers of one layout
// (a row of `stride` floats per afferent neuron, padding 0):
//  - learning: updated at every learning step of an attempt (tentative until it ends);
//  - committed: the weights as of the end of the last successful attempt;
//  - prediction: what the prediction network propagates (Eq. 2). It receives the learning
//    weights every sync_steps learning steps and at the end of every attempt; with
//    sync_steps 1 it is the learning buffer itself (synchronised every step).
// end_attempt(success) commits the attempt's changes or rolls them back; rows touched during
// the attempt are tracked, so neither costs a full copy.
//
// With the sparse kernel and sync every step, a learning step's update waits for the next
// prediction, which applies it while it reads the same rows (one pass over memory instead
// of two; the same arithmetic, bit-identical).
//
// The store also keeps the sum of the learning weights per block of rows (one block per
// delay, then the hypotheses), for the per-delay means of weight_means.csv.
#pragma once

#include <vector>

#include "kernels.hpp"
#include "population_code.hpp"

namespace hebbsim::networks {

class WeightStore {
 public:
  WeightStore() = default;
  // `rows` x `cols` weights, all zero; rows [0, block_rows * blocks) form `blocks` blocks of
  // block_rows rows, the rest one more block. `sparse`: the sparse kernel will run.
  WeightStore(int rows, int cols, int block_rows, int blocks, int sync_steps, bool sparse);

  int stride() const { return stride_; }
  // The learning weights' row j, to write the initial weights before start().
  Weight* learning_row(int j) { return w_learn_.data() + static_cast<std::size_t>(j) * stride_; }
  // Every buffer takes the learning weights; nothing is pending or touched.
  void start();

  // Eq. 2 from the prediction weights: y = sum_j u_j W[j] over the active rows in their
  // order (applying pending updates on the way), or over every row of a dense u. y is
  // stride() long; it is overwritten.
  void predict(WeightBuffer& y, const std::vector<Active>& active);
  void predict(WeightBuffer& y, const std::vector<Weight>& u);
  // One learning step: W[j] += float(eta * u_j) * err for the active rows (dense: the rows
  // with u_j != 0) of the learning weights. err is stride() long.
  void learn(const std::vector<Active>& active, double eta, const WeightBuffer& err);
  void learn(const std::vector<Weight>& u, double eta, const WeightBuffer& err);
  // Counts a learning step; every sync_steps of them the prediction weights catch up.
  void end_learning_step();
  // Commits (success) or rolls back the attempt's changes; the prediction weights are then
  // the committed ones. Returns whether the attempt changed any row.
  bool end_attempt(bool success);
  void flush();  // applies the pending update (e.g. before the weights are saved)

  const WeightBuffer& committed() const { return w_committed_; }
  // Sum of the learning weights per block (the last: the rows after the delay blocks).
  const std::vector<double>& block_sums() const { return block_sums_; }

 private:
  WeightBuffer& prediction() { return separate_prediction_ ? w_pred_ : w_learn_; }
  std::size_t block_of(int row) const {
    return row < block_rows_ * blocks_ ? row / block_rows_ : blocks_;
  }
  void update_row(int j, Weight u, double eta, double error_sum, const Weight* err);
  void touch(int row);
  void sync_prediction();
  void recompute_block_sums();

  int rows_ = 0, cols_ = 0;
  int stride_ = 0;  // floats per row: cols_ padded to a cache line
  int block_rows_ = 1, blocks_ = 0;
  int sync_steps_ = 1;
  bool separate_prediction_ = false, defer_ = false;

  WeightBuffer w_learn_, w_committed_, w_pred_;
  std::vector<char> touched_attempt_, touched_sync_;
  std::vector<int> rows_attempt_, rows_sync_;
  int steps_since_sync_ = 0;
  // The pending update: rows, their scale, the error term they share.
  std::vector<int> deferred_rows_;
  std::vector<char> deferred_flag_;
  std::vector<Weight> deferred_scale_;
  WeightBuffer deferred_err_;
  std::vector<double> block_sums_;
};

}  // namespace hebbsim::networks
