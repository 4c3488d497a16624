// The weight buffers, their updates, commit/rollback and sync: see weight_store.hpp.
#include "weight_store.hpp"

#include <algorithm>

namespace hebbsim::networks {

WeightStore::WeightStore(int rows, int cols, int block_rows, int blocks, int sync_steps,
                         bool sparse)
    : rows_(rows),
      cols_(cols),
      stride_(padded(cols)),
      block_rows_(block_rows),
      blocks_(blocks),
      sync_steps_(sync_steps),
      separate_prediction_(sync_steps > 1),
      defer_(sparse && sync_steps <= 1) {
  w_learn_.assign(static_cast<std::size_t>(rows_) * stride_, 0);
}

void WeightStore::start() {
  w_committed_ = w_learn_;
  if (separate_prediction_) w_pred_ = w_learn_;
  deferred_rows_.clear();
  deferred_flag_.assign(rows_, 0);
  deferred_scale_.assign(rows_, 0);
  touched_attempt_.assign(rows_, 0);
  touched_sync_.assign(rows_, 0);
  rows_attempt_.clear();
  rows_sync_.clear();
  recompute_block_sums();
}

// Each efferent sum accumulates row by row in the same order in both kernels, so the dense
// kernel differs only by the terms the sparse code drops.
void WeightStore::predict(WeightBuffer& y, const std::vector<Weight>& u) {
  std::fill(y.begin(), y.end(), Weight(0));
  accumulate_dense(y.data(), prediction().data(), stride_, u.data(), rows_);
}

void WeightStore::predict(WeightBuffer& y, const std::vector<Active>& active) {
  WeightBuffer& w = prediction();
  std::fill(y.begin(), y.end(), Weight(0));
  if (deferred_rows_.empty()) {
    accumulate_rows(y.data(), w.data(), stride_, active.data(), active.size());
    return;
  }
  // Runs of active rows with and without a pending update, in the active order.
  for (std::size_t begin = 0; begin < active.size();) {
    const bool pending = deferred_flag_[active[begin].index];
    std::size_t end = begin + 1;
    while (end < active.size() && deferred_flag_[active[end].index] == pending) ++end;
    if (pending) {
      update_and_accumulate_rows(y.data(), w.data(), stride_, active.data() + begin, end - begin,
                                 deferred_scale_.data(), deferred_err_.data());
      for (std::size_t a = begin; a < end; ++a) deferred_flag_[active[a].index] = 0;
    } else {
      accumulate_rows(y.data(), w.data(), stride_, active.data() + begin, end - begin);
    }
    begin = end;
  }
  flush();  // rows that were active at the last step but are not now
}

void WeightStore::flush() {
  for (int j : deferred_rows_) {
    if (!deferred_flag_[j]) continue;
    add_scaled(learning_row(j), stride_, deferred_scale_[j], deferred_err_.data());
    deferred_flag_[j] = 0;
  }
  deferred_rows_.clear();
}

namespace {

double sum_of(const WeightBuffer& err, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += err[i];
  return sum;
}

}  // namespace

void WeightStore::learn(const std::vector<Active>& active, double eta, const WeightBuffer& err) {
  const double error_sum = sum_of(err, cols_);
  if (defer_) deferred_err_ = err;
  for (const Active& a : active) update_row(a.index, a.value, eta, error_sum, err.data());
}

void WeightStore::learn(const std::vector<Weight>& u, double eta, const WeightBuffer& err) {
  const double error_sum = sum_of(err, cols_);
  if (defer_) deferred_err_ = err;
  for (int j = 0; j < rows_; ++j)
    if (u[j] != 0) update_row(j, u[j], eta, error_sum, err.data());
}

void WeightStore::update_row(int j, Weight u, double eta, double error_sum, const Weight* err) {
  const Weight scale = static_cast<Weight>(eta * u);
  if (defer_) {
    deferred_flag_[j] = 1;
    deferred_scale_[j] = scale;
    deferred_rows_.push_back(j);
  } else {
    add_scaled(learning_row(j), stride_, scale, err);
  }
  touch(j);
  block_sums_[block_of(j)] += static_cast<double>(scale) * error_sum;
}

void WeightStore::touch(int row) {
  if (!touched_attempt_[row]) {
    touched_attempt_[row] = 1;
    rows_attempt_.push_back(row);
  }
  if (separate_prediction_ && !touched_sync_[row]) {
    touched_sync_[row] = 1;
    rows_sync_.push_back(row);
  }
}

void WeightStore::end_learning_step() {
  if (++steps_since_sync_ >= sync_steps_) sync_prediction();
}

void WeightStore::sync_prediction() {
  steps_since_sync_ = 0;
  if (!separate_prediction_) return;
  const std::size_t n = stride_;
  for (int row : rows_sync_) {
    std::copy_n(w_learn_.begin() + row * n, n, w_pred_.begin() + row * n);
    touched_sync_[row] = 0;
  }
  rows_sync_.clear();
}

bool WeightStore::end_attempt(bool success) {
  flush();
  const std::size_t n = stride_;
  const bool learned = !rows_attempt_.empty();
  for (int row : rows_attempt_) {
    auto learn_row = w_learn_.begin() + row * n;
    auto committed_row = w_committed_.begin() + row * n;
    if (success)
      std::copy_n(learn_row, n, committed_row);
    else
      std::copy_n(committed_row, n, learn_row);
    if (separate_prediction_) std::copy_n(learn_row, n, w_pred_.begin() + row * n);
    touched_attempt_[row] = 0;
    touched_sync_[row] = 0;
  }
  rows_attempt_.clear();
  rows_sync_.clear();
  steps_since_sync_ = 0;
  recompute_block_sums();
  return learned;
}

void WeightStore::recompute_block_sums() {
  block_sums_.assign(blocks_ + 1, 0.0);
  const std::size_t n = stride_;
  for (int j = 0; j < rows_; ++j) {
    double sum = 0;
    for (int i = 0; i < cols_; ++i) sum += w_learn_[j * n + i];
    block_sums_[block_of(j)] += sum;
  }
}

}  // namespace hebbsim::networks
