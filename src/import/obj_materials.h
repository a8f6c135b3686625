// OBJ import's materials (internal to import/: it names tinyobjloader's types).
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_obj_loader.h>

#include "base/error.h"
#include "import/obj.h"

namespace shadelab {

// A line's words, split at spaces and tabs.
std::vector<std::string_view> splitWords(std::string_view line);

// Material libraries found as findReferencedFile finds them (a path from another machine too), or
// in `libraries` (in memory); one that is not found is left to the pre-scan's warning. Each is
// read with its maps' -s, -o and -t options completed to the three numbers tinyobjloader reads.
class LibraryReader : public tinyobj::MaterialReader {
 public:
  LibraryReader(std::string dir, const ObjLibraries* libraries)
      : dir_(std::move(dir)), libraries_(libraries) {}
  bool operator()(const std::string& id, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* names, std::string* warn, std::string* err) override;

 private:
  std::string dir_;
  const ObjLibraries* libraries_;
};

// tinyobjloader's materials as ObjMaterials, their maps loaded (found relative to `baseDir`);
// what is not read (a map_d, a bump map that is not a normal map) is a warning.
Result<std::vector<ObjMaterial>> convertMaterials(const std::vector<tinyobj::material_t>& in,
                                                  const std::string& baseDir,
                                                  std::vector<std::string>& warnings);

}  // namespace shadelab
