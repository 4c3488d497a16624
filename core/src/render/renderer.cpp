#include "render/renderer.hpp"

#include "module.hpp"

namespace hebbsim {

Renderer::Renderer() {
  using Make = RendererBackend* (*)();
  static const Make make =
      reinterpret_cast<Make>(module_symbol("libhebbsim_gl.so", "hebbsim_make_gl_renderer"));
  backend_.reset(make());
}

Renderer::~Renderer() = default;

}  // namespace hebbsim
