// make_family_hand [--vertices N] --out HAND.glb: the bundled hand decimated to about N vertices
// (default 1200) with UV seams, in metres with its fingers along -y (as the import tests' hand),
// written as skinned glTF with WebXR joint names and blended skin weights (hand_family.h).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "support/hand_family.h"

int main(int argc, char** argv) {
  int vertices = 1200;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vertices") && i + 1 < argc) vertices = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else {
      std::fprintf(stderr, "usage: make_family_hand [--vertices N] --out HAND.glb\n");
      return 2;
    }
  }
  if (out.empty() || vertices < 100) {
    std::fprintf(stderr, "usage: make_family_hand [--vertices N] --out HAND.glb  (N at least 100)\n");
    return 2;
  }
  try {
    using namespace handrig::testing;
    const FamilyHand hand = transformed(bundled_family_hand(HANDRIG_SOURCE_DIR, vertices), {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01}, {0, 0, 0}, "m");
    write_skinned_gltf(out, hand, webxr_name, {}, FamilyWeights::blended);
    std::printf("%s: %zu vertices, %zu triangles, hand length %.4f m\n", out.c_str(), hand.mesh.vertex_count(), hand.mesh.face_count(), hand.length);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_family_hand: %s\n", e.what());
    return 1;
  }
  return 0;
}
