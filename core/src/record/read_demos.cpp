// libhebbsim_demos, the reading side: what the child process that reads a dataset runs
// (record/load_demos.cpp starts it, record/demo_stream.hpp is what it sends back).
#include <cstring>
#include <vector>

#include "record/demo_stream.hpp"
#include "record/hdf5.hpp"

namespace hebbsim {
namespace {

// libhdf5 1.10 is not safe on crafted files, so only this child hands a file to it. Every
// object is checked before it is read: hard links only (no soft or external links: nothing
// outside the file is opened), no virtual or external storage, known filters only,
// attributes of one value, datasets of one or two dimensions that the file stores whole (or,
// compressed, that its budget can hold).

struct Refuse {
  std::string where, why;
};

class Extractor {
 public:
  Extractor(std::uint64_t budget, std::string& out) : budget_(budget), out_(out) {}

  void run(hid_t file) {
    const Handle data(open_member(file, "", "data", H5I_GROUP), H5Oclose, "open data");
    attributes(data, "data");
    std::vector<std::string> members = names(data, "data");
    for (const std::string& m : members) {
      if (m.rfind("demo_", 0) != 0) continue;  // mask/ and anything robomimic adds: not read
      const std::string at = "data/" + m;
      const Handle demo(open_member(data, "data", m, H5I_GROUP), H5Oclose, "open " + at);
      put(at, {demo_stream::Value::Text, 0, 0, "group", {}, {}});
      attributes(demo, at);
      for (const char* name : kDatasets)
        if (H5Lexists(demo, name, H5P_DEFAULT) > 0) dataset(demo, at, name);
      for (const char* group : kGroups) {
        if (H5Lexists(demo, group, H5P_DEFAULT) <= 0) continue;
        const Handle g(open_member(demo, at, group, H5I_GROUP), H5Oclose,
                       "open " + at + "/" + group);
        for (const std::string& n : names(g, at + "/" + group)) dataset(g, at + "/" + group, n);
      }
    }
  }

 private:
  // What replay reads of a demonstration besides its attributes.
  static constexpr const char* kDatasets[] = {"time"};
  static constexpr const char* kGroups[] = {"obs"};
  static constexpr std::size_t kMaxMembers = 1000000, kMaxAttributes = 256;
  static constexpr std::size_t kMaxText = 16 << 20;

  void put(const std::string& name, const demo_stream::Value& v) {
    demo_stream::put(out_, name, v);
  }

  void charge(std::uint64_t bytes, const std::string& at) {
    if (bytes > budget_)
      throw Refuse{at, "holds " + std::to_string(bytes) +
                           " bytes of values, more than the file's size can justify"};
    budget_ -= bytes;
  }

  // The member `name` of `loc`: a hard link to an object of `type`.
  hid_t open_member(hid_t loc, const std::string& at, const std::string& name, H5I_type_t type) {
    const std::string path = at.empty() ? name : at + "/" + name;
    if (H5Lexists(loc, name.c_str(), H5P_DEFAULT) <= 0) throw Refuse{path, "is missing"};
    H5L_info_t link{};
    if (H5Lget_info(loc, name.c_str(), &link, H5P_DEFAULT) < 0)
      throw Refuse{path, "cannot be read"};
    if (link.type != H5L_TYPE_HARD)
      throw Refuse{path, link.type == H5L_TYPE_EXTERNAL
                             ? "is an external link (to another file): a dataset must hold its data"
                             : "is a soft or user-defined link: a dataset must hold its data"};
    const hid_t id = H5Oopen(loc, name.c_str(), H5P_DEFAULT);
    if (id < 0) throw Refuse{path, "cannot be opened"};
    if (H5Iget_type(id) != type) {
      H5Oclose(id);
      throw Refuse{path, type == H5I_GROUP ? "is not a group" : "is not a dataset"};
    }
    return id;
  }

  std::vector<std::string> names(hid_t group, const std::string& at) {
    H5G_info_t info{};
    if (H5Gget_info(group, &info) < 0) throw Refuse{at, "cannot be listed"};
    if (info.nlinks > kMaxMembers) throw Refuse{at, "has more than a million members"};
    std::vector<std::string> out;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      char name[256];
      const ssize_t n = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name,
                                           sizeof name, H5P_DEFAULT);
      if (n < 0 || n >= static_cast<ssize_t>(sizeof name))
        throw Refuse{at, "has a member whose name cannot be read (or is over 255 bytes)"};
      out.emplace_back(name, static_cast<size_t>(n));
    }
    return out;
  }

  void attributes(hid_t obj, const std::string& at) {
    std::vector<std::string> list;
    hsize_t index = 0;
    auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
      auto& l = *static_cast<std::vector<std::string>*>(data);
      if (l.size() >= kMaxAttributes) return 1;
      l.emplace_back(name);
      return 0;
    };
    if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &index, collect, &list) < 0)
      throw Refuse{at, "has attributes that cannot be read"};
    for (const std::string& name : list)
      put(at + "@" + name, attribute(obj, at + "@" + name, name));
  }

  // One attribute as a value, or Refused (with why) when it is not one number or one string.
  demo_stream::Value attribute(hid_t obj, const std::string& at, const std::string& name) {
    using V = demo_stream::Value;
    const Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "open " + at);
    const Handle space(H5Aget_space(attr), H5Sclose, "space of " + at);
    const H5S_class_t shape = H5Sget_simple_extent_type(space);
    if (!(shape == H5S_SCALAR || (shape == H5S_SIMPLE && H5Sget_simple_extent_npoints(space) == 1)))
      return {V::Refused,
              0,
              0,
              "holds " + std::to_string(H5Sget_simple_extent_npoints(space)) + " values, not one",
              {},
              {}};
    const Handle type(H5Aget_type(attr), H5Tclose, "type of " + at);
    const std::size_t size = H5Tget_size(type);
    switch (H5Tget_class(type)) {
      case H5T_INTEGER: {
        long long v = 0;
        if (size > 8 || H5Aread(attr, H5T_NATIVE_LLONG, &v) < 0) break;
        return {V::Int, v, 0, "", {}, {}};
      }
      case H5T_ENUM: {  // h5py's booleans: read as the enum's own integers
        const Handle super(H5Tget_super(type), H5Tclose, "type of " + at);
        const Handle native(H5Tget_native_type(type, H5T_DIR_DEFAULT), H5Tclose, "type of " + at);
        unsigned char raw[8] = {};
        const std::size_t n = H5Tget_size(native);
        if (n == 0 || n > 8 || H5Aread(attr, native, raw) < 0) break;
        long long v = 0;
        std::memcpy(&v, raw, n);
        if (H5Tget_sign(super) == H5T_SGN_2 && n < 8 && (raw[n - 1] & 0x80))
          v -= 1LL << (8 * n);  // sign-extend
        return {V::Int, v, 0, "", {}, {}};
      }
      case H5T_FLOAT: {
        double v = 0;
        if (size > 8 || H5Aread(attr, H5T_NATIVE_DOUBLE, &v) < 0) break;
        return {V::Real, 0, v, "", {}, {}};
      }
      case H5T_STRING: {
        const Handle mem(H5Tcopy(H5T_C_S1), H5Tclose, "a string type");
        H5Tset_cset(mem, H5Tget_cset(type));
        if (H5Tis_variable_str(type) > 0) {
          H5Tset_size(mem, H5T_VARIABLE);
          char* text = nullptr;
          if (H5Aread(attr, mem, &text) < 0) break;
          const std::size_t n = text ? strnlen(text, kMaxText + 1) : 0;
          std::string v = n <= kMaxText ? std::string(text ? text : "", n) : std::string();
          H5free_memory(text);
          if (n > kMaxText) return {V::Refused, 0, 0, "is a text over 16 MiB", {}, {}};
          return {V::Text, 0, 0, std::move(v), {}, {}};
        }
        if (size == 0 || size > kMaxText)
          return {V::Refused, 0, 0, "is a text over 16 MiB", {}, {}};
        H5Tset_size(mem, size);
        std::vector<char> text(size);
        if (H5Aread(attr, mem, text.data()) < 0) break;
        return {V::Text, 0, 0, std::string(text.data(), strnlen(text.data(), size)), {}, {}};
      }
      default:
        return {V::Refused, 0, 0, "is neither a number nor a text", {}, {}};
    }
    return {V::Refused, 0, 0, "cannot be read", {}, {}};
  }

  void dataset(hid_t group, const std::string& at, const std::string& name) {
    const std::string path = at + "/" + name;
    const Handle set(open_member(group, at, name, H5I_DATASET), H5Oclose, "open " + path);
    const Handle plist(H5Dget_create_plist(set), H5Pclose, "layout of " + path);
    const H5D_layout_t layout = H5Pget_layout(plist);
    if (layout == H5D_VIRTUAL) throw Refuse{path, "is a virtual dataset: it must hold its data"};
    if (layout != H5D_COMPACT && layout != H5D_CONTIGUOUS && layout != H5D_CHUNKED)
      throw Refuse{path, "has a storage layout hebbsim does not read"};
    if (H5Pget_external_count(plist) != 0)
      throw Refuse{path, "keeps its data in external files: it must hold its data"};
    const int filters = H5Pget_nfilters(plist);
    for (int k = 0; k < filters; ++k) {
      unsigned flags = 0;
      size_t n = 0;
      const H5Z_filter_t f =
          H5Pget_filter2(plist, static_cast<unsigned>(k), &flags, &n, nullptr, 0, nullptr, nullptr);
      if (f != H5Z_FILTER_DEFLATE && f != H5Z_FILTER_SHUFFLE && f != H5Z_FILTER_FLETCHER32)
        throw Refuse{path, "is compressed with filter " + std::to_string(f) +
                               " (hebbsim reads deflate, shuffle and fletcher32)"};
    }
    const Handle type(H5Dget_type(set), H5Tclose, "type of " + path);
    const H5T_class_t kind = H5Tget_class(type);
    if ((kind != H5T_FLOAT && kind != H5T_INTEGER) || H5Tget_size(type) > 8)
      throw Refuse{path, "does not hold numbers"};
    const Handle space(H5Dget_space(set), H5Sclose, "space of " + path);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 1 || rank > 2)
      throw Refuse{path, "has " + std::to_string(rank) + " dimensions, not 1 or 2"};
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    std::uint64_t n = 1;
    for (int k = 0; k < rank; ++k) {
      if (dims[k] != 0 && n > (UINT64_MAX / 8) / dims[k])
        throw Refuse{path, "declares too many values"};
      n *= dims[k];
    }
    // Unfiltered data is in the file whole, or not at all (never written: fill values, within
    // the budget below); a dataset that stores part of what it declares is cut.
    const std::uint64_t stored = H5Dget_storage_size(set);
    if (filters == 0 && stored > 0 && stored < n * H5Tget_size(type))
      throw Refuse{path, "declares " + std::to_string(n) + " values (" +
                             std::to_string(n * H5Tget_size(type)) + " bytes) but stores " +
                             std::to_string(stored) + " bytes"};
    charge(n * sizeof(double), path);
    demo_stream::Value v{demo_stream::Value::Array, 0, 0, "", {}, {}};
    v.dims.assign(dims, dims + rank);
    v.data.resize(n);
    if (n > 0 && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data.data()) < 0)
      throw Refuse{path, "cannot be read"};
    put(path, v);
  }

  std::uint64_t budget_;
  std::string& out_;
};

// The whole dataset in `image`, read into `out` (0), or as far as it could be, ending in an
// error record that says where and why (2).
int extract(const std::string& image, std::uint64_t budget, std::string& out) {
  H5dont_atexit();  // the child ends with _exit: nothing to tidy
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    // In memory (the core driver): libhdf5 opens no file at all.
    const Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access");
    H5Pset_fapl_core(fapl, 1 << 20, 0);
    if (H5Pset_file_image(fapl, const_cast<char*>(image.data()), image.size()) < 0)
      throw Refuse{"", "cannot be handed to libhdf5"};
    const hid_t file = H5Fopen("dataset", H5F_ACC_RDONLY, fapl);
    if (file < 0) throw Refuse{"", "is not an HDF5 file libhdf5 can open"};
    const Handle closing(file, H5Fclose, "open");
    Extractor(budget, out).run(file);
  } catch (const Refuse& r) {
    demo_stream::put_error(out, r.where.empty() ? r.why : r.where + ": " + r.why);
    return 2;
  } catch (const std::runtime_error& e) {
    demo_stream::put_error(out, e.what());
    return 2;
  }
  return 0;
}

}  // namespace
}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) int hebbsim_extract_demos(
    const std::string& image, std::uint64_t budget, std::string& out) {
  return hebbsim::extract(image, budget, out);
}
