// make_family_hand [--vertices N] [--member NAME] --out HAND.glb: the bundled hand decimated to
// about N vertices (default 1200) with UV seams, in metres with its fingers along -y (as the import
// tests' hand), written as skinned glTF with WebXR joint names and blended skin weights
// (hand_family.h). --member picks another of the family (the default fit's tests'):
// `proportioned` (proximal phalanges 1.25x, distal 0.8x), `short_fingers` (both 0.8x),
// `spread_fingers` (index, ring, pinky abducted 12, 8, 15 degrees), `curled` (fingers 25/25/20 degrees at
// MCP/PIP/DIP), `tucked_thumb` (thumb CMC 20, MCP 15 degrees), `big` (not decimated: the bundled
// hand midpoint-subdivided twice, about 424,000 vertices; --vertices is ignored).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "support/hand_family.h"

int main(int argc, char** argv) {
  int vertices = 1200;
  std::string out, member = "plain";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vertices") && i + 1 < argc) vertices = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else if (!std::strcmp(argv[i], "--member") && i + 1 < argc) member = argv[++i];
    else {
      std::fprintf(stderr, "usage: make_family_hand [--vertices N] [--member plain|proportioned|short_fingers|spread_fingers|curled|tucked_thumb|big] --out HAND.glb\n");
      return 2;
    }
  }
  if (out.empty() || vertices < 100) {
    std::fprintf(stderr, "usage: make_family_hand [--vertices N] --out HAND.glb  (N at least 100)\n");
    return 2;
  }
  try {
    using namespace handrig::testing;
    FamilyHand base;
    if (member == "plain") {
      base = bundled_family_hand(HANDRIG_SOURCE_DIR, vertices);
    } else if (member == "proportioned") {
      base = proportioned_family_hand(HANDRIG_SOURCE_DIR, vertices, 1.25, 0.8);
    } else if (member == "short_fingers") {
      base = proportioned_family_hand(HANDRIG_SOURCE_DIR, vertices, 0.8, 0.8);
    } else if (member == "spread_fingers") {
      base = posed_family_hand(HANDRIG_SOURCE_DIR, vertices, spread_fingers_pose(), member);
    } else if (member == "curled") {
      base = posed_family_hand(HANDRIG_SOURCE_DIR, vertices, curled_fingers_pose(), member);
    } else if (member == "tucked_thumb") {
      base = posed_family_hand(HANDRIG_SOURCE_DIR, vertices, tucked_thumb_pose(), member);
    } else if (member == "big") {
      base = subdivided_family_hand(HANDRIG_SOURCE_DIR, 2);
    } else {
      std::fprintf(stderr, "make_family_hand: unknown --member %s\n", member.c_str());
      return 2;
    }
    const FamilyHand hand = transformed(base, {-0.01, 0, 0, 0, -0.01, 0, 0, 0, 0.01}, {0, 0, 0}, "m");
    write_skinned_gltf(out, hand, webxr_name, {}, FamilyWeights::blended);
    std::printf("%s: %zu vertices, %zu triangles, hand length %.4f m\n", out.c_str(), hand.mesh.vertex_count(), hand.mesh.face_count(), hand.length);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_family_hand: %s\n", e.what());
    return 1;
  }
  return 0;
}
