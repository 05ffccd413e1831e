// What handrig quality measures (web_crotches.h, crosstalk.h) on the bundled hand: where the webs' crotches are, how
// the other digits' skin splits at them, and crease centres.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "quality/crosstalk.h"
#include "quality/web_crotches.h"
#include "mesh/mesh_io.h"
#include "rig/digit_gap_layers.h"
#include "rig/hand_skeleton.h"

namespace handrig::quality {
namespace {

class Measures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new Mesh(read_mesh(std::string(HANDRIG_SOURCE_DIR) + "/assets/hand.obj"));
    skeleton_ = new Skeleton(hand_skeleton(default_hand_joints()));
    bones_ = new BoneLayout(bone_layout(mesh_->positions, *skeleton_));
    digit_ = new std::vector<int>(vertex_digits(*skeleton_, *bones_));
  }
  static void TearDownTestSuite() {
    delete digit_;
    delete bones_;
    delete skeleton_;
    delete mesh_;
  }
  static int joint(const std::string& name) { return *skeleton_->find(name); }
  /// "index_cmc" -> the index_mcp joint.
  static int mcp_of(int digit) {
    const std::string& name = skeleton_->joint(digit).name;
    return joint(name.substr(0, name.find('_')) + "_mcp");
  }
  static std::vector<int> fingers() { return {joint("index_cmc"), joint("middle_cmc"), joint("ring_cmc"), joint("pinky_cmc")}; }
  static Mesh* mesh_;
  static Skeleton* skeleton_;
  static BoneLayout* bones_;
  static std::vector<int>* digit_;
};
Mesh* Measures::mesh_ = nullptr;
Skeleton* Measures::skeleton_ = nullptr;
BoneLayout* Measures::bones_ = nullptr;
std::vector<int>* Measures::digit_ = nullptr;

TEST_F(Measures, EachWebsCrotchLiesBetweenItsFingersBeyondTheirKnuckles) {
  const std::vector<Crotch> crotches = web_crotches(*mesh_, *bones_, *skeleton_, *digit_, fingers());
  ASSERT_EQ(crotches.size(), 3u);  // index-middle, middle-ring, ring-pinky
  for (const Crotch& c : crotches) {
    const Joint& a = skeleton_->joint(mcp_of(c.digit_a));
    const Joint& b = skeleton_->joint(mcp_of(c.digit_b));
    const glm::dvec3& x = mesh_->positions[c.vertex];
    EXPECT_GT(x.x, std::min(a.center.x, b.center.x));
    EXPECT_LT(x.x, std::max(a.center.x, b.center.x));
    EXPECT_GT(x.y, std::max(a.center.y, b.center.y) + 1.0);  // cm: the web reaches past the knuckles
    EXPECT_GT(c.level_a, 0.2);
    EXPECT_LT(c.level_a, 0.8);
    EXPECT_GT(c.level_b, 0.2);
    EXPECT_LT(c.level_b, 0.8);
  }
}

TEST_F(Measures, TheOtherDigitsSkinSplitsAtTheCrotchesIntoFingersAndWebs) {
  const std::vector<Crotch> crotches = web_crotches(*mesh_, *bones_, *skeleton_, *digit_, fingers());
  std::vector<int> digits = fingers();
  digits.push_back(joint("thumb_cmc"));
  const int middle = joint("middle_cmc");
  const DigitSkin skin = digit_skin(*mesh_, *bones_, *skeleton_, *digit_, crotches, digits, middle, 0.1);
  std::set<int> beyond(skin.beyond_webs.begin(), skin.beyond_webs.end()), webs(skin.webs.begin(), skin.webs.end());
  for (std::size_t v = 0; v < mesh_->vertex_count(); ++v) {
    const int d = (*digit_)[v], j = bones_->owner[v];
    const bool other = d >= 0 && d != middle && std::count(digits.begin(), digits.end(), d) && skeleton_->depth(j) >= 2;
    EXPECT_EQ(other, beyond.count(static_cast<int>(v)) + webs.count(static_cast<int>(v)) == 1) << v;
    if (webs.count(static_cast<int>(v))) {
      EXPECT_EQ(skeleton_->depth(j), 2) << v;  // webs only on the proximal bones
    }
  }
  EXPECT_GT(webs.size(), 200u);
  EXPECT_GT(beyond.size(), 2 * webs.size());
  // The seam between two fingers' skins is web, not finger.
  const std::vector<int> f = fingers();
  const auto finger = [&](int v) { return std::count(f.begin(), f.end(), (*digit_)[v]) > 0; };
  for (const auto& t : mesh_->triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if ((*digit_)[a] != (*digit_)[b] && (*digit_)[a] != middle && finger(a) && finger(b)) {
        EXPECT_FALSE(beyond.count(a)) << a;
      }
    }
}

TEST_F(Measures, AProximalJointsCreasesIncludeTheCrotchesBesideItsFinger) {
  const std::vector<Crotch> crotches = web_crotches(*mesh_, *bones_, *skeleton_, *digit_, fingers());
  const auto around = [&](const char* j) { return creases(*mesh_, *skeleton_, *bones_, crotches, {joint(j)}, 1.8); };
  EXPECT_EQ(around("middle_mcp").size(), 3u);  // its centre, two webs
  EXPECT_EQ(around("pinky_mcp").size(), 2u);
  ASSERT_EQ(around("middle_pip").size(), 1u);
  // About a joint: the radius and the skin's thickness there (a finger's: under a centimetre).
  EXPECT_GT(around("middle_pip")[0].radius, 1.8 + 0.4);
  EXPECT_LT(around("middle_pip")[0].radius, 1.8 + 1.2);
  EXPECT_EQ(around("middle_mcp")[1].radius, 1.8);  // about a crotch: the radius alone
}

}  // namespace
}  // namespace handrig::quality
