// Scene-graph traversal and the look-towards rotation.
#include "scene/node.h"

#include <glm/geometric.hpp>

namespace shadelab {

void traverse(const Node& node, const NodeVisitor& visit, const glm::mat4& parentWorld) {
  glm::mat4 world = parentWorld * node.local;
  visit(node, world);
  for (const Node& child : node.children) traverse(child, visit, world);
}

const Node* findNode(const Node& root, std::string_view name) {
  if (root.name == name) return &root;
  for (const Node& child : root.children)
    if (const Node* found = findNode(child, name)) return found;
  return nullptr;
}

Node* findNode(Node& root, std::string_view name) {
  return const_cast<Node*>(findNode(static_cast<const Node&>(root), name));
}

bool worldTransform(const Node& root, std::string_view name, glm::mat4& world) {
  bool found = false;
  traverse(root, [&](const Node& node, const glm::mat4& w) {
    if (!found && node.name == name) {
      world = w;
      found = true;
    }
  });
  return found;
}

glm::mat3 rotateTowards(glm::vec3 from, glm::vec3 to, glm::vec3 up) {
  glm::vec3 z = glm::normalize(to - from);
  glm::vec3 x = glm::normalize(glm::cross(up, z));
  glm::vec3 y = glm::cross(z, x);
  return glm::mat3(x, y, z);
}

}  // namespace shadelab
