// Libraries of the runtime loaded only when first used, so that a process pays for OSMesa
// and LLVM (libhebbsim_gl) or OpenCV's codecs (libhebbsim_codecs) only if it renders or
// writes videos: `hebbsim validate` and most commands start without them.
#pragma once

#include <string>

namespace hebbsim {

// The address of `symbol` in `library` (a file name), loaded from the directory of
// libhebbsim_runtime itself (the build tree's lib/ or the installed libdir) on first use.
// Throws std::runtime_error naming the library when it cannot be loaded.
void* module_symbol(const std::string& library, const char* symbol);

}  // namespace hebbsim
