// The contract list in hebbsim/edge.hpp is what the compiler lays out: every virtual function
// of the interfaces, in vtable order, and no other. The list's types are checked by the
// compiler (static_assert); this checks the slots the compiler gave them — the change that
// would let an old plugin through the fingerprint check and then call the wrong function
// is a virtual function added, removed or moved without the list following.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <hebbsim/plugin.hpp>
#include <hebbsim/pushing_task.hpp>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace hebbsim;

// The vtable slot of a virtual member function, from the pointer to it (Itanium C++ ABI, as
// GCC and Clang implement it on x86-64 and AArch64: a pointer to a virtual member function
// holds 1 + the byte offset of its slot).
template <class F>
std::ptrdiff_t slot(F f) {
  struct Representation {
    std::ptrdiff_t ptr, adj;
  };
  static_assert(sizeof(F) == sizeof(Representation));
  Representation r;
  std::memcpy(&r, &f, sizeof r);
  EXPECT_EQ(r.ptr % 2, 1) << "not a virtual function";
  return (r.ptr - 1) / static_cast<std::ptrdiff_t>(sizeof(void*));
}

// How many slots C's vtable has: a class derived from it puts its first new virtual
// function right after them.
template <class C>
struct After : C {
  virtual void first_after() {}
};
template <class C>
std::ptrdiff_t slots_of() {
  return slot(&After<C>::first_after);
}

// Class -> the slots of its listed functions, in list order.
std::map<std::string, std::vector<std::ptrdiff_t>> listed_slots() {
  std::map<std::string, std::vector<std::ptrdiff_t>> out;
#define HEBBSIM_TEST_SLOT(C, name, ...) \
  out[#C].push_back(slot(static_cast<contract::Member<C, __VA_ARGS__>>(&C::name)));
  HEBBSIM_CONTRACT_VIRTUALS(HEBBSIM_TEST_SLOT)
  HEBBSIM_CONTRACT_PUSHING_TASK(HEBBSIM_TEST_SLOT)
#undef HEBBSIM_TEST_SLOT
  return out;
}

struct Interface {
  std::string name;
  std::ptrdiff_t first;  // the base's slots come first
  std::ptrdiff_t end;
  int destructor_slots;  // a virtual destructor declared here: 2 (complete, deleting)
};

TEST(Contract, ListsEveryVirtualFunctionInVtableOrder) {
  const auto listed = listed_slots();
  const std::vector<Interface> interfaces = {
      {"Context", 0, slots_of<Context>(), 2},
      {"Plugin", 0, slots_of<Plugin>(), 2},
      {"World", 0, slots_of<World>(), 2},
      {"tasks::PushingTask", slots_of<Plugin>(), slots_of<tasks::PushingTask>(), 0}};
  for (const Interface& c : interfaces) {
    SCOPED_TRACE(c.name);
    const auto it = listed.find(c.name);
    ASSERT_NE(it, listed.end()) << "no entry of " << c.name << " in HEBBSIM_CONTRACT_VIRTUALS";
    const std::vector<std::ptrdiff_t>& s = it->second;
    for (size_t i = 1; i < s.size(); ++i)
      EXPECT_LT(s[i - 1], s[i]) << "entry " << i << " is listed after one that comes later in "
                                << "the vtable: update HEBBSIM_CONTRACT_VIRTUALS (and bump "
                                << "HEBBSIM_API_VERSION)";
    for (std::ptrdiff_t v : s) EXPECT_TRUE(v >= c.first && v < c.end) << "slot " << v;
    EXPECT_EQ(static_cast<std::ptrdiff_t>(s.size()) + c.destructor_slots, c.end - c.first)
        << c.name << " has virtual functions the list does not name: update "
        << "HEBBSIM_CONTRACT_VIRTUALS in hebbsim/edge.hpp and bump HEBBSIM_API_VERSION";
  }
}

// The check above can fail: a class with one virtual function more than a list of its
// others has more slots than the list accounts for.
struct Listed {
  virtual ~Listed() = default;
  virtual void a() {}
};
struct OneMore : Listed {
  virtual void unlisted() {}
};
TEST(Contract, AnUnlistedVirtualFunctionIsSeen) {
  EXPECT_EQ(slots_of<Listed>(), 3);  // a() and the destructor's two
  EXPECT_EQ(slot(&OneMore::unlisted), 3);
  EXPECT_EQ(slots_of<OneMore>(), 4);
}

TEST(Contract, TheFingerprintDependsOnTheList) {
  EXPECT_NE(hebbsim::kContract, 0u);
  EXPECT_NE(hebbsim::contract::fnv1a("Plugin::step void(Context&)\n"),
            hebbsim::contract::fnv1a("Plugin::step void(const Context&)\n"));
}

}  // namespace
