// libhebbsim_demos: see record/demos.hpp.
#include "record/demos.hpp"

#include <hdf5.h>

#include <algorithm>
#include <hebbsim/signals.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace hebbsim {

namespace {

// HDF5 handles closed when they go out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

// Strings are variable-length UTF-8: what h5py reads as str.
hid_t string_type() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

void write_attr(hid_t on, const char* name, const std::string& value) {
  Handle type(string_type(), H5Tclose, "make a string type");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("write attribute ") + name);
  const char* text = value.c_str();
  check(H5Awrite(attr, type, &text), "write " + std::string(name));
}

void write_attr(hid_t on, const char* name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(on, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("write attribute ") + name);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write " + std::string(name));
}

void write_attr(hid_t on, const char* name, long long value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(on, name, H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("write attribute ") + name);
  check(H5Awrite(attr, H5T_NATIVE_LLONG, &value), "write " + std::string(name));
}

// rows x cols of `type` (a native type matching T).
template <class T>
void write_dataset(hid_t group, const std::string& name, hid_t type, const std::vector<T>& data,
                   hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose, "make a data space");
  Handle set(H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, "create dataset " + name);
  if (!data.empty())
    check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + name);
}

std::string read_string_attr(hid_t on, const char* name) {
  Handle attr(H5Aopen(on, name, H5P_DEFAULT), H5Aclose, std::string("read attribute ") + name);
  Handle type(string_type(), H5Tclose, "make a string type");
  char* text = nullptr;
  check(H5Aread(attr, type, &text), std::string("read ") + name);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

double read_number_attr(hid_t on, const char* name) {
  Handle attr(H5Aopen(on, name, H5P_DEFAULT), H5Aclose, std::string("read attribute ") + name);
  double v = 0;
  check(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), std::string("read ") + name);
  return v;
}

// A dataset of doubles: its values and (rows, cols), cols 0 for a 1-D one.
std::vector<double> read_doubles(hid_t group, const std::string& name, hsize_t& rows,
                                 hsize_t& cols) {
  Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle space(H5Dget_space(set), H5Sclose, "space of " + name);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  if (rank < 1 || rank > 2) throw std::runtime_error("HDF5: " + name + " is not 1-D or 2-D");
  rows = dims[0];
  cols = rank == 2 ? dims[1] : 0;
  std::vector<double> v(rows * std::max<hsize_t>(1, cols));
  if (!v.empty())
    check(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read " + name);
  return v;
}

class Hdf5Recorder : public DemoRecorder {
 public:
  Hdf5Recorder(const std::string& path, const ExperimentSpec& spec, bool learning_only);
  ~Hdf5Recorder() override;
  void on_network_inputs(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld* world) override;
  int demos() const override { return demos_; }

 private:
  struct File;
  std::unique_ptr<File> file_;
  std::string teacher_signal_;
  bool learning_only_;
  std::vector<double> times_;
  std::vector<std::string> names_;  // the signals, fixed at the first sample
  std::map<std::string, std::vector<Channel>> channels_;
  std::map<std::string, std::vector<double>> rows_;  // signal -> samples x channels, flat
  int demos_ = 0;
};

class Hdf5DemoFile : public DemoFile {
 public:
  explicit Hdf5DemoFile(const std::string& path);
  const std::vector<ReplayDemo>* demos(const std::string& phase) const override;
  int total() const override { return total_; }

 private:
  std::map<std::string, std::vector<ReplayDemo>> by_phase_;
  int total_ = 0;
};

// Created at the first demonstration: a run refused at setup writes nothing.
struct Hdf5Recorder::File {
  hid_t file = -1, data = -1;
  std::string path, env_args;

  void open() {
    if (file >= 0) return;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report
    file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) throw std::runtime_error("cannot create the dataset " + path);
    data = H5Gcreate2(file, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    write_attr(data, "format", std::string("hebbsim.demos/1"));
    write_attr(data, "env_args", env_args);
  }
};

Hdf5Recorder::Hdf5Recorder(const std::string& path, const ExperimentSpec& spec, bool learning_only)
    : file_(std::make_unique<File>()),
      teacher_signal_(signals::kTeacherCommand),
      learning_only_(learning_only) {
  file_->path = path;
  file_->env_args =
      nlohmann::ordered_json{
          {"env_name", spec.name}, {"seed", spec.seed}, {"config", spec.config.to_yaml()}}
          .dump();
}

Hdf5Recorder::~Hdf5Recorder() {
  if (file_->data >= 0) H5Gclose(file_->data);
  if (file_->file >= 0) H5Fclose(file_->file);
}

void Hdf5Recorder::on_network_inputs(const TickView& view) {
  if (learning_only_ && !view.attempt.learn) return;
  if (times_.empty()) {  // the attempt's first sample fixes the signals and their layouts
    names_ = view.bus.names();
    channels_.clear();
    rows_.clear();
    for (const std::string& n : names_) channels_[n] = view.bus.get(n).channels;
  }
  times_.push_back(view.attempt.time_s);
  for (const std::string& n : names_) {
    const Signal* s = view.bus.find(n);
    std::vector<double>& r = rows_[n];
    if (s && s->values.size() == channels_[n].size())
      r.insert(r.end(), s->values.begin(), s->values.end());
    else
      r.insert(r.end(), channels_[n].size(), std::nan(""));
  }
}

void Hdf5Recorder::on_attempt_end(const AttemptResult& result, SimWorld*) {
  if (learning_only_ && !result.attempt.learn) return;
  file_->open();
  const AttemptInfo& a = result.attempt;
  const std::string name = "demo_" + std::to_string(demos_);
  Handle demo(H5Gcreate2(file_->data, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Gclose, "create " + name);
  const hsize_t t = times_.size();
  write_attr(demo, "num_samples", static_cast<long long>(t));
  write_attr(demo, "number", static_cast<long long>(a.number));
  write_attr(demo, "index", static_cast<long long>(a.index));
  write_attr(demo, "phase", a.phase);
  write_attr(demo, "learn", static_cast<long long>(a.learn));
  write_attr(demo, "hypothesis", static_cast<long long>(a.hypothesis));
  write_attr(demo, "takeover_s", a.takeover_s);
  write_attr(demo, "time_limit_s", a.time_limit_s);
  write_attr(demo, "tasks", nlohmann::json(a.tasks).dump());
  write_attr(demo, "success", static_cast<long long>(result.success));
  write_attr(demo, "reason", result.reason);
  write_attr(demo, "robot_from_s", result.robot_from_s);
  write_attr(demo, "stopped_at_s", result.stopped_at_s);
  write_dataset(demo, "time", H5T_NATIVE_DOUBLE, times_, t, 0);
  Handle obs(H5Gcreate2(demo, "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
             "create obs");
  for (const std::string& n : names_) {
    const hsize_t cols = channels_[n].size();
    write_dataset(obs, n, H5T_NATIVE_DOUBLE, rows_[n], t, cols);
    nlohmann::json channels = nlohmann::json::array();
    for (const Channel& c : channels_[n])
      channels.push_back({{"name", c.name},
                          {"min", c.min},
                          {"max", c.max},
                          {"neurons", c.neurons},
                          {"unit", c.unit}});
    Handle set(H5Dopen2(obs, n.c_str(), H5P_DEFAULT), H5Dclose, "open " + n);
    write_attr(set, "channels", channels.dump());
  }
  if (rows_.count(teacher_signal_))
    write_dataset(demo, "actions", H5T_NATIVE_DOUBLE, rows_[teacher_signal_], t,
                  channels_[teacher_signal_].size());
  std::vector<double> rewards(t, 0.0);
  std::vector<unsigned char> dones(t, 0);
  if (t) {
    dones.back() = 1;
    rewards.back() = result.success ? 1.0 : 0.0;
  }
  write_dataset(demo, "rewards", H5T_NATIVE_DOUBLE, rewards, t, 0);
  write_dataset(demo, "dones", H5T_NATIVE_UCHAR, dones, t, 0);
  ++demos_;
  // The file is whole after every demonstration: a killed run keeps the ones it finished.
  if (H5Aexists(file_->data, "total") > 0) H5Adelete(file_->data, "total");
  write_attr(file_->data, "total", static_cast<long long>(demos_));
  H5Fflush(file_->file, H5F_SCOPE_GLOBAL);
  times_.clear();
}

Hdf5DemoFile::Hdf5DemoFile(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw std::runtime_error(path + " is not an HDF5 file (a dataset of `hebbsim run --record`)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path);
  try {
    Handle data(H5Gopen2(file, "data", H5P_DEFAULT), H5Gclose, "open /data");
    if (read_string_attr(data, "format") != "hebbsim.demos/1")
      throw std::runtime_error("not a hebbsim.demos/1 dataset");
    total_ = static_cast<int>(read_number_attr(data, "total"));
    for (int k = 0; k < total_; ++k) {
      const std::string name = "demo_" + std::to_string(k);
      Handle demo(H5Gopen2(data, name.c_str(), H5P_DEFAULT), H5Gclose, "open " + name);
      ReplayDemo d;
      d.number = static_cast<int>(read_number_attr(demo, "number"));
      d.success = read_number_attr(demo, "success") != 0;
      d.reason = read_string_attr(demo, "reason");
      d.robot_from_s = read_number_attr(demo, "robot_from_s");
      d.stopped_at_s = read_number_attr(demo, "stopped_at_s");
      hsize_t rows = 0, cols = 0;
      d.times = read_doubles(demo, "time", rows, cols);
      Handle obs(H5Gopen2(demo, "obs", H5P_DEFAULT), H5Gclose, "open " + name + "/obs");
      H5G_info_t info;
      check(H5Gget_info(obs, &info), "list " + name + "/obs");
      for (hsize_t i = 0; i < info.nlinks; ++i) {
        char signal[256];
        if (H5Lget_name_by_idx(obs, ".", H5_INDEX_NAME, H5_ITER_INC, i, signal, sizeof signal,
                               H5P_DEFAULT) < 0)
          throw std::runtime_error("HDF5: cannot name a signal of " + name);
        const std::vector<double> flat = read_doubles(obs, signal, rows, cols);
        if (rows != d.times.size())
          throw std::runtime_error(name + "/obs/" + signal + " has " + std::to_string(rows) +
                                   " samples for " + std::to_string(d.times.size()) + " times");
        std::vector<std::vector<double>> samples(rows);
        for (hsize_t r = 0; r < rows; ++r)
          samples[r].assign(flat.begin() + r * cols, flat.begin() + (r + 1) * cols);
        d.signals.emplace_back(signal, std::move(samples));
      }
      by_phase_[read_string_attr(demo, "phase")].push_back(std::move(d));
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

const std::vector<ReplayDemo>* Hdf5DemoFile::demos(const std::string& phase) const {
  auto it = by_phase_.find(phase);
  return it == by_phase_.end() ? nullptr : &it->second;
}

}  // namespace
}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) hebbsim::DemoRecorder* hebbsim_record_demos(
    const std::string& path, const hebbsim::ExperimentSpec& spec, bool learning_only) {
  return new hebbsim::Hdf5Recorder(path, spec, learning_only);
}

extern "C" __attribute__((visibility("default"))) hebbsim::DemoFile* hebbsim_open_demos(
    const std::string& path) {
  return new hebbsim::Hdf5DemoFile(path);
}
