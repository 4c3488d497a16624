#include "report/contribution.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <nlohmann/json.hpp>

#include "run_dir.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace hebbsim {

namespace {

constexpr int kMaxPixels = 16384, kMaxPanels = 256;  // a figure, its grid

// A whole number in 1..max, read as a double first: a cast of 1e300 to int is undefined.
int bounded(const json& v, int max, const std::string& file, const char* what) {
  const double d = v.get<double>();
  if (!(d >= 1 && d <= max) || d != std::floor(d))
    throw std::runtime_error(file + ": " + what + " " + v.dump() + " is not a whole number in 1.." +
                             std::to_string(max));
  return static_cast<int>(d);
}

// Six digits are what a figure shows; they keep the files small.
double rounded(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  const double scale = std::pow(10.0, 5 - std::floor(std::log10(std::abs(v))));
  return std::round(v * scale) / scale;
}

json numbers(const std::vector<double>& v) {
  json out = json::array();
  for (double x : v) out.push_back(rounded(x));
  return out;
}

json to_json(const FigurePanel& p) {
  json lines = json::array();
  for (const FigureLine& l : p.lines)
    lines.push_back({{"x", numbers(l.x)},
                     {"y", numbers(l.y)},
                     {"label", l.label},
                     {"colour", l.colour},
                     {"style", l.style},
                     {"width", l.width}});
  json z = json::array();
  for (const auto& row : p.heat.z) z.push_back(numbers(row));
  const FigureHeat& h = p.heat;
  return {
      {"title", p.title},
      {"xlabel", p.xlabel},
      {"ylabel", p.ylabel},
      {"lines", lines},
      {"legend", p.legend},
      {"heat",
       {{"z", z}, {"x", {h.xmin, h.xmax}}, {"y", {h.ymin, h.ymax}}, {"range", {h.zmin, h.zmax}}}}};
}

FigurePanel panel_of(const json& j) {
  FigurePanel p;
  p.title = j.at("title").get<std::string>();
  p.xlabel = j.at("xlabel").get<std::string>();
  p.ylabel = j.at("ylabel").get<std::string>();
  p.legend = j.at("legend").get<bool>();
  for (const json& l : j.at("lines"))
    p.lines.push_back({l.at("x").get<std::vector<double>>(), l.at("y").get<std::vector<double>>(),
                       l.at("label").get<std::string>(), l.at("colour").get<int>(),
                       l.at("style").get<int>(), l.at("width").get<double>()});
  const json& h = j.at("heat");
  p.heat.z = h.at("z").get<std::vector<std::vector<double>>>();
  p.heat.xmin = h.at("x").at(0), p.heat.xmax = h.at("x").at(1);
  p.heat.ymin = h.at("y").at(0), p.heat.ymax = h.at("y").at(1);
  p.heat.zmin = h.at("range").at(0), p.heat.zmax = h.at("range").at(1);
  return p;
}

void write(const std::string& run_dir, const std::string& name, const json& j) {
  fs::create_directories(run_dir + "/figures");
  write_file_atomically(run_dir + "/figures/" + name + ".json", j.dump() + "\n");
}

}  // namespace

void save_contribution(const std::string& run_dir, const Figure& f) {
  json panels = json::array();
  for (const FigurePanel& p : f.panels) panels.push_back(to_json(p));
  write(run_dir, f.name,
        {{"figure",
          {{"name", f.name},
           {"caption", f.caption},
           {"size", {f.width, f.height}},
           {"grid", {f.columns, f.rows}},
           {"panels", panels},
           {"images", f.images}}}});
}

void save_contribution(const std::string& run_dir, const ReportTable& t) {
  write(run_dir, t.name,
        {{"table",
          {{"name", t.name}, {"caption", t.caption}, {"header", t.header}, {"rows", t.rows}}}});
}

const Figure* Contributions::figure(const std::string& name) const {
  for (const Figure& f : figures)
    if (f.name == name) return &f;
  return nullptr;
}

Contributions read_contributions(const std::string& run_dir) {
  Contributions c;
  const std::string dir = run_dir + "/figures";
  if (!fs::is_directory(dir)) return c;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    try {
      const json j = read_json_file(file);
      if (j.contains("figure")) {
        const json& f = j.at("figure");
        Figure fig;
        fig.name = f.at("name").get<std::string>();
        fig.caption = f.at("caption").get<std::string>();
        fig.width = bounded(f.at("size").at(0), kMaxPixels, file, "size");
        fig.height = bounded(f.at("size").at(1), kMaxPixels, file, "size");
        fig.columns = bounded(f.at("grid").at(0), kMaxPanels, file, "grid");
        fig.rows = bounded(f.at("grid").at(1), kMaxPanels, file, "grid");
        for (const json& p : f.at("panels")) fig.panels.push_back(panel_of(p));
        fig.images = f.at("images").get<std::vector<std::string>>();
        // Pictures the plugin saved in its run: a name inside the run directory, nothing else.
        for (const std::string& image : fig.images)
          if (image.empty() || image.front() == '/' || image.find("..") != std::string::npos)
            throw std::runtime_error(file + ": image '" + image +
                                     "' is not a file inside the run directory");
        if (fig.columns * fig.rows > kMaxPanels)
          throw std::runtime_error(file + ": figure '" + fig.name + "' has more than " +
                                   std::to_string(kMaxPanels) + " panels");
        c.figures.push_back(std::move(fig));
      } else {
        const json& t = j.at("table");
        c.tables.push_back({t.at("name").get<std::string>(), t.at("caption").get<std::string>(),
                            t.at("header").get<std::vector<std::string>>(),
                            t.at("rows").get<std::vector<std::vector<std::string>>>()});
      }
    } catch (const json::exception& e) {
      throw std::runtime_error(file + ": not a contributed figure or table (" + e.what() + ")");
    }
  }
  return c;
}

plot::Figure to_plot(const Figure& f) {
  plot::Figure out;
  out.width = f.width, out.height = f.height, out.columns = f.columns, out.rows = f.rows;
  for (const FigurePanel& p : f.panels) {
    plot::Panel q;
    q.title = p.title, q.xlabel = p.xlabel, q.ylabel = p.ylabel, q.legend = p.legend;
    for (const FigureLine& l : p.lines)
      q.lines.push_back({l.x, l.y, l.colour, l.style, l.width, l.label});
    q.heat.z = p.heat.z;
    q.heat.xmin = p.heat.xmin, q.heat.xmax = p.heat.xmax;
    q.heat.ymin = p.heat.ymin, q.heat.ymax = p.heat.ymax;
    q.heat.zmin = p.heat.zmin, q.heat.zmax = p.heat.zmax;
    out.panels.push_back(std::move(q));
  }
  return out;
}

std::string table_html(const ReportTable& t) {
  auto cell = [](const std::string& tag, const std::string& s) {
    std::string out = "<" + tag + ">";
    for (char c : s) out += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
    return out + "</" + tag + ">";
  };
  std::string html = "<table><tr>";
  for (const std::string& h : t.header) html += cell("th", h);
  html += "</tr>\n";
  for (const auto& row : t.rows) {
    html += "<tr>";
    for (const std::string& v : row) html += cell("td", v);
    html += "</tr>\n";
  }
  return html + "</table>";
}

}  // namespace hebbsim
