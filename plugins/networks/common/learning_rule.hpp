// The learning rule, apart from where it is applied (as Nengo separates a rule from the
// connection it runs on). A rule here has the form
//
//     dw_ij = eta * u_j * f(e, e_pred)_i
//
// u the afferent code, e the target (teacher) code, e_pred the prediction network's output of
// the same step: the rule gives only the error term f, one value per efferent neuron; the
// weight store applies it as a rank-1 update, W[j] += (eta * u_j) * f, on the rows of the
// active afferent neurons. A new rule is one class below and one line in make_learning_rule.
//
// Why this shape: the sparse kernel touches only the rows of active afferent neurons, and
// applies each step's update row by row, deferred and fused into the next prediction's pass
// over the same rows; rows nobody touched are never read. So the interface cannot express
// rules that depend on w itself (Oja's dw_ij = eta*y_i*(u_j - y_i*w_ij), weight decay: they
// change inactive rows too and read w in the update), per-synapse state (eligibility traces)
// or an error term that differs per afferent row; those need their own kernel.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "population_code.hpp"

namespace hebbsim::networks {

class LearningRule {
 public:
  virtual ~LearningRule() = default;
  virtual const char* name() const = 0;   // the plugin's name and the weights file's "rule"
  virtual const char* title() const = 0;  // in the start message: "<title> network: ..."
  // err[i] = f(e, e_pred)_i for i < n.
  virtual void error_term(const Weight* e, const Weight* e_pred, Weight* err, int n) const = 0;
  // An error-correcting (LMS) rule: a step is stable only for eta*|u|^2 < 2 (warned once).
  virtual bool is_lms() const = 0;
  // The `eta` parameter's default and doc string.
  virtual const char* default_eta() const = 0;
  virtual const char* eta_doc() const = 0;
};

// Eq. 3: f = e - e_pred.
class PredictiveHebbianRule : public LearningRule {
 public:
  const char* name() const override { return "predictive_hebbian"; }
  const char* title() const override { return "predictive Hebbian"; }
  void error_term(const Weight* e, const Weight* e_pred, Weight* err, int n) const override {
    for (int i = 0; i < n; ++i) err[i] = e[i] - e_pred[i];
  }
  bool is_lms() const override { return true; }
  const char* default_eta() const override { return "0.002"; }
  const char* eta_doc() const override {
    return "learning rate of Eq. 3. Each step is LMS: stable for 0 < eta*|u|^2 < 2, "
           "|u|^2 ~ 1.03 x active populations (~194 at the paper's size, so < 0.0103; "
           "the default gives eta*|u|^2 ~ 0.4)";
  }
};

// The authors' earlier work: f = e (no prediction term).
class HebbianRule : public LearningRule {
 public:
  const char* name() const override { return "hebbian"; }
  const char* title() const override { return "Hebbian"; }
  void error_term(const Weight* e, const Weight*, Weight* err, int n) const override {
    for (int i = 0; i < n; ++i) err[i] = e[i];
  }
  bool is_lms() const override { return false; }
  const char* default_eta() const override { return "0.0001"; }
  const char* eta_doc() const override {
    return "learning rate of the plain Hebbian rule dw = eta*u*e (weights grow "
           "without bound; the decoded command is scale-free)";
  }
};

// The rule called `name`; throws std::invalid_argument for an unknown one.
inline std::unique_ptr<const LearningRule> make_learning_rule(const std::string& name) {
  if (name == "predictive_hebbian") return std::make_unique<PredictiveHebbianRule>();
  if (name == "hebbian") return std::make_unique<HebbianRule>();
  throw std::invalid_argument("no learning rule '" + name + "'");
}

}  // namespace hebbsim::networks
