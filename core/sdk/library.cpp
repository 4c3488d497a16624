#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <functional>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <hebbsim/library.hpp>
#include <vector>

namespace hebbsim {

namespace {

#if defined(__x86_64__)
constexpr int kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr int kMachine = EM_AARCH64;
#else
constexpr int kMachine = -1;  // not checked here: the dynamic loader refuses another machine
#endif

std::string range_text(std::uint64_t from, std::uint64_t n) {
  return "bytes " + std::to_string(from) + " to " + std::to_string(from + n);
}

// Whether [offset, offset + n) lies within [0, size), without overflowing.
bool inside(std::uint64_t offset, std::uint64_t n, std::uint64_t size) {
  return offset <= size && n <= size - offset;
}

// What keeps ELF header `eh` from being a shared library's of this machine, or "".
std::string header_problem(const Elf64_Ehdr& eh) {
  if (eh.e_ident[EI_MAG0] != ELFMAG0 || eh.e_ident[EI_MAG1] != ELFMAG1 ||
      eh.e_ident[EI_MAG2] != ELFMAG2 || eh.e_ident[EI_MAG3] != ELFMAG3)
    return "it is not an ELF file (no ELF magic number)";
  if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB)
    return "it is not a 64-bit little-endian ELF file";
  if (eh.e_type != ET_DYN)
    return "it is not a shared library (ELF type " + std::to_string(eh.e_type) + ")";
  if (kMachine >= 0 && eh.e_machine != kMachine)
    return "it is built for another machine (ELF machine " + std::to_string(eh.e_machine) + ")";
  if (eh.e_ehsize != sizeof(Elf64_Ehdr) || eh.e_phentsize != sizeof(Elf64_Phdr) ||
      eh.e_phnum == 0 || eh.e_phnum == PN_XNUM)
    return "its ELF header is damaged";
  return "";
}

// Reads the program headers into `ph`: what keeps them or their segments from lying within the
// file, or "". `dynamic` becomes the dynamic segment's.
std::string segments_problem(int fd, const Elf64_Ehdr& eh, std::uint64_t size,
                             std::vector<Elf64_Phdr>& ph, const Elf64_Phdr*& dynamic) {
  const std::uint64_t ph_bytes = std::uint64_t(eh.e_phnum) * sizeof(Elf64_Phdr);
  if (!inside(eh.e_phoff, ph_bytes, size))
    return "it is cut short: its program headers (" + range_text(eh.e_phoff, ph_bytes) +
           ") end past the file's " + std::to_string(size) + " bytes";
  ph.resize(eh.e_phnum);
  if (::pread(fd, ph.data(), ph_bytes, static_cast<off_t>(eh.e_phoff)) !=
      static_cast<ssize_t>(ph_bytes))
    return "its program headers cannot be read";
  dynamic = nullptr;
  bool loads = false;
  for (size_t i = 0; i < ph.size(); ++i) {
    const Elf64_Phdr& p = ph[i];
    if (!inside(p.p_offset, p.p_filesz, size))
      return "it is cut short: segment " + std::to_string(i) + " (" +
             range_text(p.p_offset, p.p_filesz) + ") ends past the file's " + std::to_string(size) +
             " bytes";
    if (p.p_type == PT_LOAD) {
      loads = true;
      if (p.p_filesz > p.p_memsz ||
          (p.p_align > 1 &&
           ((p.p_align & (p.p_align - 1)) != 0 || p.p_offset % p.p_align != p.p_vaddr % p.p_align)))
        return "its segment " + std::to_string(i) + " is damaged";
    }
    if (p.p_type == PT_DYNAMIC) dynamic = &p;
  }
  if (!loads || !dynamic) return "it has no loadable segments or no dynamic section";
  return "";
}

// What keeps the dynamic section, and every table it names, from lying in the loaded segments'
// file parts (`ph`), or "".
std::string dynamic_problem(int fd, const std::vector<Elf64_Phdr>& ph, const Elf64_Phdr& dynamic) {
  auto file_backed = [&](std::uint64_t addr, std::uint64_t n) {
    for (const Elf64_Phdr& p : ph)
      if (p.p_type == PT_LOAD && addr >= p.p_vaddr && inside(addr - p.p_vaddr, n, p.p_filesz))
        return true;
    return false;
  };
  if (!file_backed(dynamic.p_vaddr, dynamic.p_filesz))
    return "its dynamic section lies outside its loaded segments";
  std::vector<Elf64_Dyn> dyn(dynamic.p_filesz / sizeof(Elf64_Dyn));
  const std::uint64_t dyn_bytes = dyn.size() * sizeof(Elf64_Dyn);
  if (::pread(fd, dyn.data(), dyn_bytes, static_cast<off_t>(dynamic.p_offset)) !=
      static_cast<ssize_t>(dyn_bytes))
    return "its dynamic section cannot be read";
  std::uint64_t values[DT_NUM] = {}, strsz = 0;
  bool seen[DT_NUM] = {};
  std::vector<std::uint64_t> names;  // string table offsets (DT_NEEDED, DT_SONAME, ...)
  for (const Elf64_Dyn& d : dyn) {
    if (d.d_tag == DT_NULL) break;
    if (d.d_tag >= 0 && d.d_tag < DT_NUM) values[d.d_tag] = d.d_un.d_val, seen[d.d_tag] = true;
    if (d.d_tag == DT_NEEDED || d.d_tag == DT_SONAME || d.d_tag == DT_RPATH ||
        d.d_tag == DT_RUNPATH)
      names.push_back(d.d_un.d_val);
    if (d.d_tag == DT_STRSZ) strsz = d.d_un.d_val;
  }
  const struct {
    int table, size;
    const char* what;
  } tables[] = {{DT_STRTAB, DT_STRSZ, "string table"},
                {DT_RELA, DT_RELASZ, "relocations"},
                {DT_JMPREL, DT_PLTRELSZ, "PLT relocations"},
                {DT_INIT_ARRAY, DT_INIT_ARRAYSZ, "constructors"},
                {DT_FINI_ARRAY, DT_FINI_ARRAYSZ, "destructors"},
                {DT_SYMTAB, -1, "symbol table"},
                {DT_HASH, -1, "hash table"}};
  for (const auto& t : tables)
    if (seen[t.table] && !file_backed(values[t.table], t.size >= 0 ? values[t.size] : 1))
      return std::string("its ") + t.what + " lies outside its loaded segments";
  if (!seen[DT_STRTAB]) return "its dynamic section has no string table";
  for (std::uint64_t n : names)
    if (n >= strsz) return "its dynamic section names a string past its string table";
  return "";
}

// What keeps the section headers, and the sections they describe, from lying within the file,
// or "". The loader does not read them, tools and debuggers do.
std::string sections_problem(int fd, const Elf64_Ehdr& eh, std::uint64_t size) {
  if (eh.e_shoff == 0 || eh.e_shnum == 0) return "";
  const std::uint64_t sh_bytes = std::uint64_t(eh.e_shnum) * sizeof(Elf64_Shdr);
  if (eh.e_shentsize != sizeof(Elf64_Shdr) || !inside(eh.e_shoff, sh_bytes, size))
    return "it is cut short: its section headers (" + range_text(eh.e_shoff, sh_bytes) +
           ") end past the file's " + std::to_string(size) + " bytes";
  std::vector<Elf64_Shdr> sh(eh.e_shnum);
  if (::pread(fd, sh.data(), sh_bytes, static_cast<off_t>(eh.e_shoff)) !=
      static_cast<ssize_t>(sh_bytes))
    return "its section headers cannot be read";
  for (size_t i = 0; i < sh.size(); ++i)
    if (sh[i].sh_type != SHT_NOBITS && !inside(sh[i].sh_offset, sh[i].sh_size, size))
      return "it is cut short: section " + std::to_string(i) + " (" +
             range_text(sh[i].sh_offset, sh[i].sh_size) + ") ends past the file's " +
             std::to_string(size) + " bytes";
  return "";
}

// What keeps the file `fd` (`size` bytes) from being a shared library of this machine whose
// every table lies within the file, or "". The dynamic loader maps and follows all of them
// without checking they are there.
std::string elf_problem(int fd, std::uint64_t size) {
  Elf64_Ehdr eh{};
  if (size < sizeof eh || ::pread(fd, &eh, sizeof eh, 0) != sizeof eh)
    return "it is shorter than an ELF header (" + std::to_string(size) + " bytes)";
  std::vector<Elf64_Phdr> ph;
  const Elf64_Phdr* dynamic = nullptr;
  std::string why = header_problem(eh);
  if (why.empty()) why = segments_problem(fd, eh, size, ph, dynamic);
  if (why.empty()) why = dynamic_problem(fd, ph, *dynamic);
  if (why.empty()) why = sections_problem(fd, eh, size);
  return why;
}

// Loads each library in turn in one child process, from `paths[first]` on, until one of them
// takes the child down (damage the ELF check cannot see, a constructor that crashes or
// hangs): that one's index and why, or {paths.size(), ""} when none did. Before each library
// the child writes its index to a pipe of its own (not stderr, where a library's output could
// look like one), as one 4-byte record: atomic, and 16 384 of them fit the pipe, so the child
// never waits on it. (fork resets the loader's lock in the child: safe with threads.)
std::pair<size_t, std::string> probe_from(const std::vector<std::string>& paths, size_t first,
                                          const Library::Trial& trial) {
  constexpr int kSeconds = 30;  // per library
  int err[2], marks[2];
  if (::pipe2(err, O_CLOEXEC) != 0) return {paths.size(), ""};
  if (::pipe2(marks, O_CLOEXEC | O_NONBLOCK) != 0) {
    ::close(err[0]), ::close(err[1]);
    return {paths.size(), ""};
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {err[0], err[1], marks[0], marks[1]}) ::close(fd);
    return {paths.size(), ""};  // no child to try them in: the checks above are all there is
  }
  if (pid == 0) {
    ::dup2(err[1], 2);  // what the loader says when it gives up
    const rlimit none{0, 0};
    ::setrlimit(RLIMIT_CORE, &none);
    for (size_t i = first; i < paths.size(); ++i) {
      const std::uint32_t index = static_cast<std::uint32_t>(i);
      if (::write(marks[1], &index, sizeof index) != ssize_t(sizeof index)) ::_exit(0);
      ::alarm(kSeconds);
      // A clean failure (dlopen's error, an exception) is the parent's to report.
      if (void* handle = ::dlopen(paths[i].c_str(), RTLD_NOW | RTLD_LOCAL)) try {
          if (trial) trial(Library::in_child(paths[i], handle));
        } catch (...) {
        }
    }
    ::_exit(0);
  }
  ::close(err[1]), ::close(marks[1]);
  std::string said;  // the last 4 KiB of the child's stderr
  char buf[512];
  for (ssize_t n; (n = ::read(err[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    said.append(buf, static_cast<size_t>(n));
    if (said.size() > 4096) said.erase(0, said.size() - 4096);
  }
  ::close(err[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  size_t at = first;  // the library the child began last
  for (std::uint32_t index; ::read(marks[0], &index, sizeof index) == ssize_t(sizeof index);)
    at = index;
  ::close(marks[0]);
  while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {paths.size(), ""};
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    return {at, "loading it did not finish in " + std::to_string(kSeconds) +
                    " s (tried in a child process)"};
  if (WIFSIGNALED(status))
    return {at, "loading it crashed (signal " + std::to_string(WTERMSIG(status)) + ": " +
                    strsignal(WTERMSIG(status)) + "; tried first in a child process)"};
  return {at, "the dynamic loader gave up on it (exit " + std::to_string(WEXITSTATUS(status)) +
                  (said.empty() ? std::string() : ": " + said) + ")"};
}

}  // namespace

std::shared_ptr<Library> Library::open(const std::string& path, const Trial& trial) {
  Opened opened = std::move(open_all({path}, trial).front());
  if (opened.refused) throw *opened.refused;
  return opened.library;
}

std::vector<Library::Opened> Library::open_all(const std::vector<std::string>& paths,
                                               const Trial& trial) {
  const std::string cannot = "not a shared library that can be loaded: ";
  std::vector<Opened> out(paths.size());
  std::vector<std::string> to_try;  // those the checks pass, tried in one child
  std::vector<size_t> index;
  for (size_t i = 0; i < paths.size(); ++i) try {
      const InputFile file(paths[i], kMaxLibraryBytes);  // a FIFO or a device never reaches dlopen
      const std::string problem = elf_problem(file.fd(), file.size());
      if (!problem.empty()) throw ConfigError({paths[i], 0, 0}, cannot + problem);
      to_try.push_back(paths[i]), index.push_back(i);
    } catch (const ConfigError& e) {
      out[i].refused = e;
    }
  for (size_t next = 0; next < to_try.size();) {
    const auto [at, why] = probe_from(to_try, next, trial);
    if (at >= to_try.size()) break;
    out[index[at]].refused = ConfigError({to_try[at], 0, 0}, cannot + why);
    next = at + 1;
  }
  for (size_t k = 0; k < to_try.size(); ++k) {
    if (out[index[k]].refused) continue;  // it took the child down
    const std::string& path = to_try[k];
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      out[index[k]].refused =
          ConfigError({path, 0, 0}, std::string("cannot be loaded: ") + (why ? why : "?"));
      continue;
    }
    out[index[k]].library = std::shared_ptr<Library>(new Library(path, handle));
  }
  return out;
}

Library::~Library() = default;  // loaded for the life of the process (library.hpp)

void* Library::symbol(const char* name) const { return dlsym(handle_, name); }

}  // namespace hebbsim
