// glTF container checks and tinygltf's parse, through our file callbacks and limits.
#include "import/gltf_container.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "base/file.h"
#include "base/json_depth.h"

namespace shadelab::gltf_detail {

namespace {

namespace fs = std::filesystem;

constexpr uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;
constexpr uint32_t kChunkBin = 0x004E4942;

uint32_t readU32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;  // glTF is little-endian, as is every machine we build for
}

// The GLB container: header, a JSON chunk, an optional BIN chunk, every length inside the file.
Result<std::string_view> glbJson(std::span<const uint8_t> bytes) {
  if (bytes.size() < 20) return makeError("GLB: {} bytes, shorter than its header", bytes.size());
  if (readU32(bytes.data()) != kGlbMagic) return makeError("GLB: not a glTF binary file");
  uint32_t version = readU32(bytes.data() + 4), length = readU32(bytes.data() + 8);
  if (version != 2) return makeError("GLB: version {}, expected 2", version);
  if (length > bytes.size())
    return makeError("GLB: header says {} bytes, the file has {}", length, bytes.size());
  uint64_t jsonLength = readU32(bytes.data() + 12);
  if (readU32(bytes.data() + 16) != kChunkJson)
    return makeError("GLB: the first chunk is not JSON");
  if (20 + jsonLength > length)
    return makeError("GLB: JSON chunk of {} bytes runs past the file's {}", jsonLength, length);
  uint64_t next = 20 + ((jsonLength + 3) & ~uint64_t(3));
  if (next + 8 <= length) {
    uint64_t binLength = readU32(bytes.data() + next);
    if (readU32(bytes.data() + next + 4) == kChunkBin && next + 8 + binLength > length)
      return makeError("GLB: BIN chunk of {} bytes runs past the file's {}", binLength, length);
  }
  return std::string_view(reinterpret_cast<const char*>(bytes.data() + 20), jsonLength);
}

// tinygltf's file access, through us: sizes capped, never a write, the failure remembered.
struct LoadContext {
  const GltfLimits* limits;
  std::string failure;  // the first file that could not be read, and why
  tinygltf::Model* model;
  std::string baseDir;
};

// tinygltf asks for baseDir/uri; a uri written with '\\' or on another machine is looked for
// as findReferencedFile looks (next to the model).
std::string located(const std::string& path, const LoadContext& ctx) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return path;
  std::string prefix = ctx.baseDir + "/";
  std::string written = path.starts_with(prefix) ? path.substr(prefix.size()) : path;
  return findReferencedFile(ctx.baseDir, written).value_or(path);
}

bool fileExists(const std::string& path, void* user) {
  std::error_code ec;
  return fs::is_regular_file(located(path, *static_cast<LoadContext*>(user)), ec);
}

std::string expandFilePath(const std::string& path, void*) {
  return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
  auto* ctx = static_cast<LoadContext*>(user);
  auto bytes = readFile(located(path, *ctx), ctx->limits->maxFileBytes);  // regular, capped
  if (bytes) {
    out->assign(bytes->begin(), bytes->end());
    return true;
  }
  if (ctx->failure.empty()) ctx->failure = bytes.error().message;  // names the file
  if (err) *err = bytes.error().message;
  return false;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
  if (err) *err = "writing is not allowed";
  return false;
}

// Keeps an image's encoded bytes; we decode the ones materials use, with our size limits.
// tinygltf hands over a buffer view's bytes without checking that the view lies inside its
// buffer, so that is checked here before a byte is read.
bool keepImageBytes(tinygltf::Image* image, const int index, std::string* err, std::string*, int,
                    int, const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<LoadContext*>(user);
  if (image->bufferView >= 0) {
    const auto& views = ctx->model->bufferViews;
    const auto& view = views[size_t(image->bufferView)];            // tinygltf checked the index
    const auto& buffer = ctx->model->buffers[size_t(view.buffer)];  // and this one
    if (view.byteOffset > buffer.data.size() ||
        view.byteLength > buffer.data.size() - view.byteOffset) {
      if (err)
        *err += fmt::format("image {}: buffer view {} ({} bytes at {}) runs past its buffer's {}\n",
                            index, image->bufferView, view.byteLength, view.byteOffset,
                            buffer.data.size());
      return false;
    }
  }
  if (size < 0) {
    if (err) *err += fmt::format("image {}: {} bytes\n", index, size);
    return false;
  }
  image->image.assign(bytes, bytes + size);
  image->width = image->height = 0;  // still encoded
  image->component = 0;
  return true;
}

}  // namespace

std::string firstLine(const std::string& text) {
  size_t a = text.find_first_not_of(" \n\r\t");
  if (a == std::string::npos) return "";
  size_t b = text.find_first_of("\r\n", a);
  return printable(text.substr(a, b == std::string::npos ? std::string::npos : b - a));
}

bool finiteFloat(double x) {
  return std::isfinite(x) && std::abs(x) <= double(FLT_MAX);
}
bool finite(std::span<const double> v) {
  return std::all_of(v.begin(), v.end(), finiteFloat);
}

int componentBytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

const char* componentName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "an unknown component type";
  }
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// Element i's component c as a float: normalized integers mapped to 0..1 or -1..1 (glTF 3.11),
// others as they are.
float component(const Elements& e, size_t i, int c) {
  const uint8_t* p = e.data + i * e.stride;
  auto as = [&]<class T>(T, float scale) {
    T v;
    std::memcpy(&v, p + sizeof(T) * size_t(c), sizeof(T));
    return e.normalized ? std::max(float(v) / scale, -1.0f) : float(v);
  };
  switch (e.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p + 4 * c, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return as(uint8_t{}, 255.0f);
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return as(int8_t{}, 127.0f);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return as(uint16_t{}, 65535.0f);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return as(int16_t{}, 32767.0f);
    default:
      return 0.0f;
  }
}

Result<tinygltf::Model> readGltfModel(std::span<const uint8_t> bytes, const std::string& name,
                                      const std::string& baseDir, const GltfLimits& limits,
                                      std::string& warn) {
  if (bytes.size() > limits.maxFileBytes)
    return makeError("{}: {} bytes, more than the {} allowed", name, bytes.size(),
                     limits.maxFileBytes);
  bool binary = bytes.size() >= 4 && readU32(bytes.data()) == kGlbMagic;
  std::string_view json(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (binary) {
    auto j = glbJson(bytes);
    if (!j) return makeError("{}: {}", name, j.error().message);
    json = *j;
  }
  if (auto r = checkJsonDepth(json, limits.maxJsonDepth); !r)
    return makeError("{}: {}", name, r.error().message);

  tinygltf::Model model;
  LoadContext ctx{.limits = &limits, .model = &model, .baseDir = baseDir};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({fileExists, expandFilePath, readWholeFile, writeWholeFile, &ctx});
  loader.SetImageLoader(keepImageBytes, &ctx);
  loader.SetPreserveImageChannels(true);
  std::string err;
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                              unsigned(bytes.size()), baseDir)
                : loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                             unsigned(json.size()), baseDir);
  } catch (const std::exception& e) {  // the JSON library throws on some malformed input
    return makeError("{}: malformed glTF: {}", name, firstLine(e.what()));
  }
  if (!ok) {
    if (!ctx.failure.empty()) return makeError("{}: {}", name, printable(ctx.failure));
    std::string line = firstLine(err.empty() ? warn : err);
    if (line.starts_with("File not found : "))
      return makeError("{}: cannot find '{}' (looked in {})", name, line.substr(17), baseDir);
    return makeError("{}: {}", name, line.empty() ? "tinygltf could not parse it" : line);
  }
  // A required extension we do not decode (Draco, meshopt, ...) is refused by name, before its
  // data reads as plain accessors.
  for (const std::string& required : model.extensionsRequired)
    if (std::find(std::begin(kDecodedExtensions), std::end(kDecodedExtensions), required) ==
        std::end(kDecodedExtensions))
      return makeError("{}: requires {}, which shadelab does not decode", name,
                       printable(required));
  return model;
}

}  // namespace shadelab::gltf_detail
