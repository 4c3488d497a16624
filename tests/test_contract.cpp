// The contract list in hebbsim/edge.hpp is what the headers declare: every virtual function
// of the interfaces, in declaration (vtable) order. The list's types are checked by the
// compiler (static_assert); this checks that no virtual function was added, removed,
// renamed or moved without the list following — the change that would let an old plugin
// through the fingerprint check and then call the wrong function.
#include <gtest/gtest.h>

#include <fstream>
#include <hebbsim/plugin.hpp>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Class name -> its virtual functions in order, from the contract list (the "C::f type" lines).
std::map<std::string, std::vector<std::string>> listed() {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream lines(hebbsim::contract::kVirtuals);
  std::string line;
  while (std::getline(lines, line)) {
    const std::string qualified = line.substr(0, line.find(' '));
    const size_t sep = qualified.rfind("::");
    std::string cls = qualified.substr(0, sep);
    if (cls.rfind("tasks::", 0) == 0) cls = cls.substr(7);
    out[cls].push_back(qualified.substr(sep + 2));
  }
  return out;
}

// The virtual functions (destructors aside) declared in `cls`'s body in `header`.
std::vector<std::string> declared(const std::string& header, const std::string& cls) {
  std::string text = read(std::string(HEBBSIM_SOURCE_DIR) + "/core/include/hebbsim/" + header);
  text = std::regex_replace(text, std::regex("//[^\n]*"), "");                   // comments out
  text = std::regex_replace(text, std::regex("virtual\\s+~\\w+\\s*\\("), "~(");  // destructors
  const std::regex head("class HEBBSIM_API " + cls + "\\b[^{;]*\\{");
  std::smatch m;
  if (!std::regex_search(text, m, head)) return {"<no class " + cls + " in " + header + ">"};
  const size_t begin = m.position(0) + m.length(0);
  const size_t end = text.find("\n};", begin);
  const std::string body = text.substr(begin, end - begin);
  std::vector<std::string> names;
  const std::regex virtual_fn("virtual\\s+[^;{(]*?\\b(\\w+)\\s*\\(");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), virtual_fn);
       it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1].str());
  return names;
}

TEST(Contract, ListsEveryVirtualFunctionInDeclarationOrder) {
  const auto list = listed();
  const std::vector<std::pair<std::string, std::string>> classes = {
      {"plugin.hpp", "Context"},
      {"plugin.hpp", "Plugin"},
      {"world.hpp", "World"},
      {"pushing_task.hpp", "PushingTask"}};
  for (const auto& [header, cls] : classes) {
    SCOPED_TRACE(cls);
    const std::vector<std::string> found = declared(header, cls);
    const auto it = list.find(cls);
    std::vector<std::string> expected;
    if (it != list.end()) expected = it->second;
    EXPECT_EQ(found, expected) << "update HEBBSIM_CONTRACT_VIRTUALS in hebbsim/edge.hpp and bump "
                                  "kApiVersion";
  }
}

TEST(Contract, TheFingerprintDependsOnTheList) {
  EXPECT_NE(hebbsim::kContract, 0u);
  EXPECT_NE(hebbsim::contract::fnv1a("Plugin::step void(Context&)\n"),
            hebbsim::contract::fnv1a("Plugin::step void(const Context&)\n"));
}

}  // namespace
