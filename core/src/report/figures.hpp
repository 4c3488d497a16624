// The report's figures, each from the files a run or a sweep wrote. Each returns what it
// drew, or throws (std::runtime_error) saying which data is missing.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "report/report.hpp"

namespace hebbsim {

// Fig. 5: success per condition with Wilson intervals, beside the paper's figures.
ReportFigure figure_success(const nlohmann::json& sweep, const std::string& out);
// Conditions broken down by a column (`by: target`): per study, the success of each value
// over the study's conditions in order (e.g. forgetting curves), or bars for a study of one
// condition. Null when no condition has a breakdown.
std::optional<ReportFigure> figure_breakdown(const nlohmann::json& sweep, const std::string& out);
// Where each attempt started and how it ended (success, stopped, time limit, off the
// table, wrong target): one top view per panel, of the `phase` attempts of its runs pooled,
// for the runs whose attempts have start_x and start_y. Does failure gather in part of the
// start square? Null when no panel has a start.
struct StartsPanel {
  std::string title;
  std::vector<std::string> runs;  // run directories
  std::string phase;
};
std::optional<ReportFigure> figure_starts(const std::vector<StartsPanel>& panels,
                                          const std::string& out);
// The panels of a sweep (`dir`, its sweep.json read): one per condition, every seed pooled.
std::vector<StartsPanel> starts_of_sweep(const nlohmann::json& sweep, const std::string& dir);
// The panels of a run (`dir`, its summary.json read): one per phase, training included.
std::vector<StartsPanel> starts_of_run(const nlohmann::json& summary, const std::string& dir);
// Fig. 6-8: arm and neck joints of the successful attempts of `phase`, by target, with the
// takeover marked; the hand's x-y paths, teacher (training) against robot (phase).
std::vector<ReportFigure> figures_trajectories(const std::string& run, const std::string& phase,
                                               const std::string& out);
// A parameter grid: success per cell over the first two axes (pooled over seeds and any
// further axes), one panel per condition; with one axis, conditions along y. The Wilson
// interval of every cell is in a table beside it.
ReportFigure figure_grid(const nlohmann::json& sweep, const std::string& out);
// Fig. 19's measure (cup following): the palm's distance to the carried cup over the time
// since the carry began, every followed test attempt of every run, one panel per study.
// `studies`: label -> run directories (their attempts.csv have follow_* columns).
ReportFigure figure_following(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& studies,
    const std::string& out);
// The runs under `dir` (a run, or a sweep's runs/STUDY/seedN) that measured cup following.
std::vector<std::pair<std::string, std::vector<std::string>>> following_runs(
    const std::string& dir);
// The figures and tables a run's plugins contributed (report/contribution.hpp), drawn into
// `out`; the tables' HTML is appended to `tables`. Those named in `except` are left out.
std::vector<ReportFigure> figures_contributed(const std::string& run, const std::string& out,
                                              std::vector<std::string>& tables,
                                              const std::vector<std::string>& except = {});
// One contributed figure of a run (by name) drawn into `out`; none when the run has none.
std::optional<ReportFigure> figure_contributed(const std::string& run, const std::string& name,
                                               const std::string& out);
// Two runs' contributed mean-weight figures (kFigureMeanWeights) side by side: the predictive
// network against its baseline on the same demonstrations.
ReportFigure figure_weight_growth(const std::string& predictive_run,
                                  const std::string& baseline_run, const std::string& out);

}  // namespace hebbsim
