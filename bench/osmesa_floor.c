/* The least an OSMesa renderer can do for one snapshot, as a floor to measure quatview against
 * (docs/PERFORMANCE.md, "Snapshot start-up"): load libOSMesa, make a 3.3 core context, compile a
 * two-line Lambert shader, draw TRIANGLES triangles of a generated sphere into a 4x multisampled
 * WxH framebuffer, resolve, read back, and write the pixels as a PNG (libpng, default settings).
 * No file is parsed and no material exists: whatever quatview spends beyond this is its own.
 *
 *   osmesa_floor OUT.png [WIDTH HEIGHT [TRIANGLES]]   (default 512 512 2)
 *
 * Built by bench/CMakeLists.txt (`cmake --build build --target osmesa_floor`) or by hand:
 *   cc -O2 bench/osmesa_floor.c -o osmesa_floor $(pkg-config --cflags --libs osmesa libpng) -lm
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glcorearb.h>
#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>

static const char* kVertex =
    "#version 330 core\nlayout(location=0) in vec3 p; out vec3 n;\n"
    "void main() { n = p; gl_Position = vec4(0.8 * p.xy, -0.5 * p.z, 1.0); }\n";
static const char* kFragment =
    "#version 330 core\nin vec3 n; out vec4 c;\n"
    "void main() { c = vec4(vec3(0.1 + 0.9 * max(dot(normalize(n), normalize(vec3(0.3, 0.5, 1.0))), 0.0)), 1.0); }\n";

#define GL_FUNCTIONS(X)                                                                                               \
  X(PFNGLCREATESHADERPROC, glCreateShader) X(PFNGLSHADERSOURCEPROC, glShaderSource)                                  \
  X(PFNGLCOMPILESHADERPROC, glCompileShader) X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                              \
  X(PFNGLATTACHSHADERPROC, glAttachShader) X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                    \
  X(PFNGLUSEPROGRAMPROC, glUseProgram) X(PFNGLGENBUFFERSPROC, glGenBuffers) X(PFNGLBINDBUFFERPROC, glBindBuffer)     \
  X(PFNGLBUFFERDATAPROC, glBufferData) X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                                \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray) X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)              \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray) X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)      \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer) X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                    \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                                                                   \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample)                                       \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)                                                             \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer) X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)

/* GL 1.1 entry points come from GL/gl.h and libOSMesa's exports; later ones through OSMesaGetProcAddress. */
#define DECLARE(type, name) static type p_##name;
GL_FUNCTIONS(DECLARE)
#define LOAD(type, name) p_##name = (type)OSMesaGetProcAddress(#name);

static GLuint shader(GLenum kind, const char* source) {
  GLuint s = p_glCreateShader(kind);
  p_glShaderSource(s, 1, &source, NULL);
  p_glCompileShader(s);
  return s;
}

/* An indexed UV sphere with at least `triangles` triangles (as models are drawn: shared vertices). */
static float* sphere(long triangles, long* vertexCount, unsigned** indices, long* indexCount) {
  long rings = 1;
  while (4 * rings * rings < triangles) ++rings;
  const long segments = 2 * rings;
  *vertexCount = (rings + 1) * (segments + 1);
  float* v = malloc(sizeof(float) * 3 * (size_t)*vertexCount);
  long k = 0;
  for (long i = 0; i <= rings; ++i)
    for (long j = 0; j <= segments; ++j) {
      const double theta = M_PI * (double)i / (double)rings, phi = 2.0 * M_PI * (double)j / (double)segments;
      v[k++] = (float)(sin(theta) * cos(phi));
      v[k++] = (float)cos(theta);
      v[k++] = (float)(sin(theta) * sin(phi));
    }
  *indexCount = rings * segments * 6;
  *indices = malloc(sizeof(unsigned) * (size_t)*indexCount);
  k = 0;
  for (long i = 0; i < rings; ++i)
    for (long j = 0; j < segments; ++j) {
      const unsigned a = (unsigned)(i * (segments + 1) + j), b = a + (unsigned)(segments + 1);
      const unsigned quad[6] = {a, b, b + 1, a, b + 1, a + 1};
      for (int c = 0; c < 6; ++c) (*indices)[k++] = quad[c];
    }
  return v;
}

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4 && argc != 5) {
    fprintf(stderr, "usage: osmesa_floor OUT.png [WIDTH HEIGHT [TRIANGLES]]\n");
    return 2;
  }
  const int width = argc >= 4 ? atoi(argv[2]) : 512, height = argc >= 4 ? atoi(argv[3]) : 512;
  const long triangles = argc == 5 ? atol(argv[4]) : 2;
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, NULL);
  static unsigned char tiny[4];
  if (!context || !OSMesaMakeCurrent(context, tiny, GL_UNSIGNED_BYTE, 1, 1)) return 3;
  GL_FUNCTIONS(LOAD)

  GLuint program = p_glCreateProgram();
  p_glAttachShader(program, shader(GL_VERTEX_SHADER, kVertex));
  p_glAttachShader(program, shader(GL_FRAGMENT_SHADER, kFragment));
  p_glLinkProgram(program);

  long vertexCount = 0, indexCount = 0;
  unsigned* indices = NULL;
  float* vertices = sphere(triangles, &vertexCount, &indices, &indexCount);
  GLuint vao, vbo, ibo;
  p_glGenVertexArrays(1, &vao);
  p_glBindVertexArray(vao);
  p_glGenBuffers(1, &vbo);
  p_glBindBuffer(GL_ARRAY_BUFFER, vbo);
  p_glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * 3 * (size_t)vertexCount), vertices, GL_STATIC_DRAW);
  free(vertices);
  p_glGenBuffers(1, &ibo);
  p_glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  p_glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(unsigned) * (size_t)indexCount), indices,
                 GL_STATIC_DRAW);
  free(indices);
  p_glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, NULL);
  glEnableVertexAttribArray(0);

  GLuint framebuffers[2], renderbuffers[3];
  p_glGenFramebuffers(2, framebuffers);
  p_glGenRenderbuffers(3, renderbuffers);
  p_glBindFramebuffer(GL_FRAMEBUFFER, framebuffers[0]);
  p_glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  p_glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width, height);
  p_glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers[0]);
  p_glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
  p_glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, width, height);
  p_glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers[1]);
  p_glBindFramebuffer(GL_FRAMEBUFFER, framebuffers[1]);
  p_glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[2]);
  p_glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  p_glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers[2]);

  p_glBindFramebuffer(GL_FRAMEBUFFER, framebuffers[0]);
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  p_glUseProgram(program);
  glDrawElements(GL_TRIANGLES, (GLsizei)indexCount, GL_UNSIGNED_INT, NULL);
  p_glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers[0]);
  p_glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers[1]);
  p_glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  p_glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers[1]);
  unsigned char* pixels = malloc((size_t)width * (size_t)height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

  FILE* out = fopen(argv[1], "wb");
  if (!out) return 3;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) return 3;
  png_init_io(png, out);
  png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = height - 1; y >= 0; --y) png_write_row(png, pixels + (size_t)y * (size_t)width * 4);
  png_write_end(png, NULL);
  png_destroy_write_struct(&png, &info);
  fclose(out);
  free(pixels);
  OSMesaDestroyContext(context);
  return 0;
}
