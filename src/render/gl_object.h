#pragma once
// One GL object name owned by one C++ object: made by make(), deleted with its owner, moved but never
// copied (a copy would delete the name twice). Every GL name the renderer keeps is held by one of these,
// so a constructor that throws half way frees what it made. Internal to the renderer; the GL context
// must be current wherever one is made or destroyed.
#include <utility>

#include <glad/gl.h>

namespace quatview {

enum class GlKind { Buffer, VertexArray, Texture, Framebuffer, Renderbuffer };

template <GlKind Kind>
class GlObject {
 public:
  GlObject() = default;  // no name (0)
  ~GlObject() { reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }

  // A new name of this kind.
  static GlObject make() {
    GlObject object;
    switch (Kind) {
      case GlKind::Buffer: glGenBuffers(1, &object.name_); break;
      case GlKind::VertexArray: glGenVertexArrays(1, &object.name_); break;
      case GlKind::Texture: glGenTextures(1, &object.name_); break;
      case GlKind::Framebuffer: glGenFramebuffers(1, &object.name_); break;
      case GlKind::Renderbuffer: glGenRenderbuffers(1, &object.name_); break;
    }
    return object;
  }

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }

  // Deletes the name (nothing when there is none).
  void reset() {
    if (!name_) return;
    switch (Kind) {
      case GlKind::Buffer: glDeleteBuffers(1, &name_); break;
      case GlKind::VertexArray: glDeleteVertexArrays(1, &name_); break;
      case GlKind::Texture: glDeleteTextures(1, &name_); break;
      case GlKind::Framebuffer: glDeleteFramebuffers(1, &name_); break;
      case GlKind::Renderbuffer: glDeleteRenderbuffers(1, &name_); break;
    }
    name_ = 0;
  }

 private:
  GLuint name_ = 0;
};

using GlBuffer = GlObject<GlKind::Buffer>;
using GlVertexArray = GlObject<GlKind::VertexArray>;
using GlTexture = GlObject<GlKind::Texture>;
using GlFramebuffer = GlObject<GlKind::Framebuffer>;
using GlRenderbuffer = GlObject<GlKind::Renderbuffer>;

}  // namespace quatview
