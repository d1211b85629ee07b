#pragma once
// The renderer's own framebuffers: the 4x MSAA draw target with its single-sampled resolve target, and
// the measuring target (one float sample per pixel). Internal to the renderer.
#include <string>

#include <glad/gl.h>

#include "core/error.h"

namespace quatview {

// A multisampled colour+depth target and the single-sample colour target it resolves into.
class Framebuffers {
 public:
  ~Framebuffers() { release(); }
  void ensure(int width, int height, GLint samples) {
    if (width == width_ && height == height_ && samples == samples_) return;
    release();
    width_ = width;
    height_ = height;
    samples_ = samples;
    glGenRenderbuffers(3, renderbuffers_);
    glGenFramebuffers(2, framebuffers_);
    // Draw target: multisampled when samples > 1.
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
    check("draw");
    // Resolve target.
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffers_[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[2]);
    check("resolve");
  }
  GLuint draw() const { return framebuffers_[0]; }
  GLuint resolved() const { return framebuffers_[1]; }
  int width() const { return width_; }
  int height() const { return height_; }
  GLint samples() const { return samples_; }  // as asked: 0 single-sampled

 private:
  static void check(const char* which) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw SystemError(std::string("the ") + which + " framebuffer is incomplete (status " + std::to_string(status) +
                        ")");
  }
  void release() {
    if (!width_) return;
    glDeleteFramebuffers(2, framebuffers_);
    glDeleteRenderbuffers(3, renderbuffers_);
    width_ = height_ = 0;
  }
  GLuint framebuffers_[2] = {};
  GLuint renderbuffers_[3] = {};
  int width_ = 0, height_ = 0;
  GLint samples_ = 0;
};

// The measuring target: one sample per pixel (each pixel is one surface point), float colour and a
// float linear-depth attachment, no blending.
class MeasureTargets {
 public:
  ~MeasureTargets() { release(); }
  void ensure(int width, int height) {
    if (width == width_ && height == height_) return;
    release();
    width_ = width;
    height_ = height;
    glGenRenderbuffers(3, renderbuffers_);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    const GLenum formats[3] = {GL_RGBA32F, GL_R32F, GL_DEPTH_COMPONENT24};
    const GLenum attachments[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_DEPTH_ATTACHMENT};
    for (int i = 0; i < 3; ++i) {
      glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, renderbuffers_[i]);
    }
    const GLenum drawBuffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, drawBuffers);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw SystemError("the measuring framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
  GLuint framebuffer() const { return framebuffer_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release() {
    if (!width_) return;
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(3, renderbuffers_);
    width_ = height_ = 0;
  }
  GLuint framebuffer_ = 0;
  GLuint renderbuffers_[3] = {};
  int width_ = 0, height_ = 0;
};

}  // namespace quatview
