#pragma once
// The renderer's own framebuffers: the 4x MSAA draw target with its single-sampled resolve target, and
// the measuring target (one float sample per pixel). Each owns its GL objects (gl_object.h): moved,
// never copied. Internal to the renderer.
#include <algorithm>
#include <array>
#include <string>

#include <glad/gl.h>

#include "core/error.h"
#include "render/gl_object.h"

namespace quatview {

// Throws SystemError naming `which` unless the framebuffer bound now is complete.
inline void requireCompleteFramebuffer(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw SystemError(std::string("the ") + which + " framebuffer is incomplete (status " + std::to_string(status) +
                      ")");
}

// A multisampled colour+depth target and the single-sample colour target it resolves into, and
// whether the resolve target holds what was drawn last.
class Framebuffers {
 public:
  // Targets of width x height (reallocated only when a size or the sample count changes).
  void ensure(int width, int height, GLint samples) {
    if (width == width_ && height == height_ && samples == samples_) return;
    *this = Framebuffers();
    drawColor_ = GlRenderbuffer::make();
    drawDepth_ = GlRenderbuffer::make();
    resolvedColor_ = GlRenderbuffer::make();
    draw_ = GlFramebuffer::make();
    resolved_ = GlFramebuffer::make();
    // Draw target: multisampled when samples > 1.
    glBindRenderbuffer(GL_RENDERBUFFER, drawColor_.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, drawDepth_.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, draw_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawColor_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, drawDepth_.get());
    requireCompleteFramebuffer("draw");
    // Resolve target.
    glBindRenderbuffer(GL_RENDERBUFFER, resolvedColor_.get());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolvedColor_.get());
    requireCompleteFramebuffer("resolve");
    width_ = width;
    height_ = height;
    samples_ = samples;
  }
  GLuint draw() const { return draw_.get(); }
  GLuint resolved() const { return resolved_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }
  GLint samples() const { return samples_; }  // as asked: 0 single-sampled

  // A new frame is in the draw target; the resolve target is stale until resolve().
  void drawn() { isResolved_ = false; }
  bool isResolved() const { return isResolved_; }
  // The draw target's samples into the resolve target, once per frame drawn.
  void resolve() {
    if (isResolved_) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    isResolved_ = true;
  }

 private:
  GlRenderbuffer drawColor_, drawDepth_, resolvedColor_;
  GlFramebuffer draw_, resolved_;
  int width_ = 0, height_ = 0;
  GLint samples_ = 0;
  bool isResolved_ = false;
};

// KHR_materials_transmission's target: what the frame's opaque primitives (and the environment
// background) send towards the eye, single-sampled, as linear RGBA16F radiance premultiplied by coverage
// (alpha 0 where nothing was drawn), with every mip level for the blur of rough surfaces. The frame's
// own size, so a smooth thin wall reads exactly the texel under its pixel.
class TransmissionTarget {
 public:
  void ensure(int width, int height) {
    if (width == width_ && height == height_) return;
    *this = TransmissionTarget();
    color_ = GlTexture::make();
    depth_ = GlRenderbuffer::make();
    framebuffer_ = GlFramebuffer::make();
    glBindTexture(GL_TEXTURE_2D, color_.get());
    levels_ = 1;
    for (int w = width, h = height; w > 1 || h > 1; w = std::max(w / 2, 1), h = std::max(h / 2, 1)) ++levels_;
    for (int level = 0, w = width, h = height; level < levels_; ++level, w = std::max(w / 2, 1), h = std::max(h / 2, 1))
      glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA16F, w, h, 0, GL_RGBA, GL_HALF_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels_ - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_.get());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
    requireCompleteFramebuffer("transmission");
    width_ = width;
    height_ = height;
  }
  GLuint framebuffer() const { return framebuffer_.get(); }
  GLuint texture() const { return color_.get(); }
  int width() const { return width_; }

 private:
  GlTexture color_;
  GlRenderbuffer depth_;
  GlFramebuffer framebuffer_;
  int width_ = 0, height_ = 0, levels_ = 0;
};

// The measuring target: one sample per pixel (each pixel is one surface point), float colour and a
// float linear-depth attachment, no blending.
class MeasureTargets {
 public:
  void ensure(int width, int height) {
    if (width == width_ && height == height_) return;
    *this = MeasureTargets();
    framebuffer_ = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    const GLenum formats[3] = {GL_RGBA32F, GL_R32F, GL_DEPTH_COMPONENT24};
    const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
    for (std::size_t i = 0; i < renderbuffers_.size(); ++i) {
      renderbuffers_[i] = GlRenderbuffer::make();
      glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i].get());
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, renderbuffers_[i].get());
    }
    const GLenum drawBuffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, drawBuffers);
    requireCompleteFramebuffer("measuring");
    width_ = width;
    height_ = height;
  }
  GLuint framebuffer() const { return framebuffer_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  GlFramebuffer framebuffer_;
  std::array<GlRenderbuffer, 3> renderbuffers_;
  int width_ = 0, height_ = 0;
};

// The pick pass's target: one pixel, which the pass's viewport places over the picked pixel of the
// frame (so it rasterises exactly what the frame's pixel covers): the scene position, the linear depth,
// the mesh position, the view and mesh normals (float) and the ids (integers), with a depth buffer.
class PickTarget {
 public:
  static constexpr int kColorAttachments = 6;
  void ensure() {
    if (framebuffer_) return;
    framebuffer_ = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    const GLenum formats[kColorAttachments + 1] = {GL_RGBA32F, GL_R32F,    GL_RGBA32F,          GL_RGBA32F,
                                                   GL_RGBA32F, GL_RGBA32I, GL_DEPTH_COMPONENT24};
    GLenum drawBuffers[kColorAttachments];
    for (std::size_t i = 0; i < renderbuffers_.size(); ++i) {
      const bool depth = i == kColorAttachments;
      const GLenum attachment = depth ? GL_DEPTH_ATTACHMENT : GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
      if (!depth) drawBuffers[i] = attachment;
      renderbuffers_[i] = GlRenderbuffer::make();
      glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i].get());
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], 1, 1);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffers_[i].get());
    }
    glDrawBuffers(kColorAttachments, drawBuffers);
    requireCompleteFramebuffer("picking");
  }
  GLuint framebuffer() const { return framebuffer_.get(); }

 private:
  GlFramebuffer framebuffer_;
  std::array<GlRenderbuffer, kColorAttachments + 1> renderbuffers_;
};

}  // namespace quatview
