/* The least an OSMesa renderer can do for one snapshot, as a floor to measure quatview against
 * (docs/PERFORMANCE.md, "Snapshot start-up"): load libOSMesa, make a 3.3 core context, compile a
 * two-line Lambert shader, draw the triangles into a 4x multisampled WxH framebuffer, resolve, read
 * back, and write the pixels as a PNG (libpng, default settings). The triangles are TRIANGLES of a
 * generated sphere (no file at all), or every triangle primitive of MODEL.glb / MODEL.gltf as a bare
 * tinygltf parse reads it (the least a glTF renderer reads): each placed by its node's world transform
 * into one array, the file's data freed before the upload, the whole fitted into the view. No
 * material, no check, no conversion: whatever quatview spends beyond this is its own.
 *
 *   osmesa_floor OUT.png [WIDTH HEIGHT [TRIANGLES | MODEL]]   (default 512 512 2)
 *
 * Built by bench/CMakeLists.txt (`cmake --build build --target osmesa_floor`) or by hand:
 *   c++ -O2 bench/osmesa_floor.cpp -o osmesa_floor $(pkg-config --cflags --libs osmesa libpng tinygltf)
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GL/osmesa.h>
#include <png.h>
#include <tiny_gltf.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

static const char* kVertex =
    "#version 330 core\nlayout(location=0) in vec3 p; out vec3 n;\n"
    "void main() { n = p; gl_Position = vec4(0.8 * p.xy, -0.5 * p.z, 1.0); }\n";
static const char* kFragment =
    "#version 330 core\nin vec3 n; out vec4 c;\n"
    "void main() { c = vec4(vec3(0.1 + 0.9 * max(dot(normalize(n), normalize(vec3(0.3, 0.5, 1.0))), 0.0)), 1.0); }\n";

// clang-format off
#define GL_FUNCTIONS(X) \
  X(PFNGLCREATESHADERPROC, glCreateShader) \
  X(PFNGLSHADERSOURCEPROC, glShaderSource) \
  X(PFNGLCOMPILESHADERPROC, glCompileShader) \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram) \
  X(PFNGLATTACHSHADERPROC, glAttachShader) \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram) \
  X(PFNGLUSEPROGRAMPROC, glUseProgram) \
  X(PFNGLGENBUFFERSPROC, glGenBuffers) \
  X(PFNGLBINDBUFFERPROC, glBindBuffer) \
  X(PFNGLBUFFERDATAPROC, glBufferData) \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays) \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer) \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray) \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers) \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer) \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers) \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer) \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample) \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer) \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)
// clang-format on

/* GL 1.1 entry points come from GL/gl.h and libOSMesa's exports; later ones through OSMesaGetProcAddress. */
#define DECLARE(type, name) static type p_##name;
GL_FUNCTIONS(DECLARE)
#define LOAD(type, name) p_##name = (type)OSMesaGetProcAddress(#name);

static GLuint shader(GLenum kind, const char* source) {
  GLuint s = p_glCreateShader(kind);
  p_glShaderSource(s, 1, &source, nullptr);
  p_glCompileShader(s);
  return s;
}

struct Mesh {
  std::vector<float> vertices;  // x y z, within the unit sphere
  std::vector<unsigned> indices;
};

/* An indexed UV sphere with at least `triangles` triangles (as models are drawn: shared vertices). */
static Mesh sphere(long triangles) {
  long rings = 1;
  while (4 * rings * rings < triangles) ++rings;
  const long segments = 2 * rings;
  Mesh mesh;
  for (long i = 0; i <= rings; ++i)
    for (long j = 0; j <= segments; ++j) {
      const double theta = M_PI * (double)i / (double)rings, phi = 2.0 * M_PI * (double)j / (double)segments;
      mesh.vertices.insert(mesh.vertices.end(),
                           {(float)(sin(theta) * cos(phi)), (float)cos(theta), (float)(sin(theta) * sin(phi))});
    }
  for (long i = 0; i < rings; ++i)
    for (long j = 0; j < segments; ++j) {
      const unsigned a = (unsigned)(i * (segments + 1) + j), b = a + (unsigned)(segments + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
    }
  return mesh;
}

static glm::mat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::mat4(glm::make_mat4(node.matrix.data()));
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3)
    m[3] = glm::vec4((float)node.translation[0], (float)node.translation[1], (float)node.translation[2], 1.0f);
  if (node.rotation.size() == 4)
    m *= glm::mat4_cast(
        glm::quat((float)node.rotation[3], (float)node.rotation[0], (float)node.rotation[1], (float)node.rotation[2]));
  if (node.scale.size() == 3)
    m = glm::scale(m, glm::vec3((float)node.scale[0], (float)node.scale[1], (float)node.scale[2]));
  return m;
}

/* The bytes of element i of an accessor (no sparse, no normalisation: the floor reads plain files). */
static const unsigned char* element(const tinygltf::Model& model, const tinygltf::Accessor& accessor, size_t i) {
  const tinygltf::BufferView& view = model.bufferViews[(size_t)accessor.bufferView];
  const size_t stride = view.byteStride ? view.byteStride
                                        : (size_t)tinygltf::GetComponentSizeInBytes((uint32_t)accessor.componentType) *
                                              (size_t)tinygltf::GetNumComponentsInType((uint32_t)accessor.type);
  return model.buffers[(size_t)view.buffer].data.data() + view.byteOffset + accessor.byteOffset + i * stride;
}

static void addNode(const tinygltf::Model& model, int index, const glm::mat4& parent, Mesh& out) {
  const tinygltf::Node& node = model.nodes[(size_t)index];
  const glm::mat4 world = parent * localMatrix(node);
  if (node.mesh >= 0)
    for (const tinygltf::Primitive& p : model.meshes[(size_t)node.mesh].primitives) {
      const auto position = p.attributes.find("POSITION");
      if (p.mode != TINYGLTF_MODE_TRIANGLES || position == p.attributes.end()) continue;
      const tinygltf::Accessor& positions = model.accessors[(size_t)position->second];
      const unsigned base = (unsigned)(out.vertices.size() / 3);
      for (size_t v = 0; v < positions.count; ++v) {
        float xyz[3];
        std::memcpy(xyz, element(model, positions, v), sizeof xyz);
        const glm::vec4 w = world * glm::vec4(xyz[0], xyz[1], xyz[2], 1.0f);
        out.vertices.insert(out.vertices.end(), {w.x, w.y, w.z});
      }
      if (p.indices < 0) {
        for (unsigned v = 0; v < positions.count; ++v) out.indices.push_back(base + v);
        continue;
      }
      const tinygltf::Accessor& indices = model.accessors[(size_t)p.indices];
      for (size_t i = 0; i < indices.count; ++i) {
        const unsigned char* e = element(model, indices, i);
        unsigned value = 0;
        if (indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) value = *e;
        if (indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) value = *(const uint16_t*)(const void*)e;
        if (indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) value = *(const uint32_t*)(const void*)e;
        out.indices.push_back(base + value);
      }
    }
  for (int child : node.children) addNode(model, child, world, out);
}

/* Every triangle of the model's default scene in world space, then centred and scaled into the unit
 * sphere; the parsed file is freed on return. Exits 2 when tinygltf cannot read it. */
static Mesh readModel(const std::string& path) {
  Mesh mesh;
  {
    tinygltf::Model model;
    tinygltf::TinyGLTF gltf;
    std::string error, warning;
    const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    if (!(binary ? gltf.LoadBinaryFromFile(&model, &error, &warning, path)
                 : gltf.LoadASCIIFromFile(&model, &error, &warning, path))) {
      fprintf(stderr, "osmesa_floor: %s: %s\n", path.c_str(), error.c_str());
      exit(2);
    }
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if ((size_t)scene < model.scenes.size())
      for (int root : model.scenes[(size_t)scene].nodes) addNode(model, root, glm::mat4(1.0f), mesh);
  }
  glm::vec3 low(INFINITY), high(-INFINITY);
  for (size_t v = 0; v < mesh.vertices.size(); v += 3) {
    low = glm::min(low, glm::make_vec3(&mesh.vertices[v]));
    high = glm::max(high, glm::make_vec3(&mesh.vertices[v]));
  }
  const glm::vec3 centre = (low + high) * 0.5f;
  const float radius = glm::length(high - low) * 0.5f;
  for (size_t v = 0; v < mesh.vertices.size(); ++v)
    mesh.vertices[v] = (mesh.vertices[v] - centre[static_cast<glm::length_t>(v % 3)]) / radius;
  return mesh;
}

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4 && argc != 5) {
    fprintf(stderr, "usage: osmesa_floor OUT.png [WIDTH HEIGHT [TRIANGLES | MODEL]]\n");
    return 2;
  }
  const int width = argc >= 4 ? atoi(argv[2]) : 512, height = argc >= 4 ? atoi(argv[3]) : 512;
  const std::string shape = argc == 5 ? argv[4] : "2";
  const bool file = shape.find_first_not_of("0123456789") != std::string::npos;
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  static unsigned char tiny[4];
  if (!context || !OSMesaMakeCurrent(context, tiny, GL_UNSIGNED_BYTE, 1, 1)) return 3;
  GL_FUNCTIONS(LOAD)

  GLuint program = p_glCreateProgram();
  p_glAttachShader(program, shader(GL_VERTEX_SHADER, kVertex));
  p_glAttachShader(program, shader(GL_FRAGMENT_SHADER, kFragment));
  p_glLinkProgram(program);

  Mesh mesh = file ? readModel(shape) : sphere(atol(shape.c_str()));
  const GLsizei indexCount = (GLsizei)mesh.indices.size();
  GLuint vao, vbo, ibo;
  p_glGenVertexArrays(1, &vao);
  p_glBindVertexArray(vao);
  p_glGenBuffers(1, &vbo);
  p_glBindBuffer(GL_ARRAY_BUFFER, vbo);
  p_glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(sizeof(float) * mesh.vertices.size()), mesh.vertices.data(),
                 GL_STATIC_DRAW);
  std::vector<float>().swap(mesh.vertices);
  p_glGenBuffers(1, &ibo);
  p_glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  p_glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(sizeof(unsigned) * mesh.indices.size()), mesh.indices.data(),
                 GL_STATIC_DRAW);
  std::vector<unsigned>().swap(mesh.indices);
  p_glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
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
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  p_glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers[0]);
  p_glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers[1]);
  p_glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  p_glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers[1]);
  unsigned char* pixels = (unsigned char*)malloc((size_t)width * (size_t)height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

  FILE* out = fopen(argv[1], "wb");
  if (!out) return 3;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) return 3;
  png_init_io(png, out);
  png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = height - 1; y >= 0; --y) png_write_row(png, pixels + (size_t)y * (size_t)width * 4);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  fclose(out);
  free(pixels);
  OSMesaDestroyContext(context);
  return 0;
}
