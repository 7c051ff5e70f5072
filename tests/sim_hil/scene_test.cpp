#include "snbv/sim_hil/scene.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "snbv/config/loader.hpp"
#include "snbv/sim_hil/scene_schema.hpp"

namespace {

const std::string kScenes = std::string(SNBV_SOURCE_DIR) + "/config/scenes";

std::string loadError(const std::string& yaml) {
  auto r = snbv::config::loadText(yaml, "s.yaml", snbv::sim::sceneSchema());
  EXPECT_FALSE(r.hasValue()) << yaml;
  return r ? std::string() : r.error().message();
}

const char* kMinimal = R"(name: t
room: {size_m: [4, 4, 3]}
start: {position_m: [1, 1, 1], yaw_deg: 0}
objects:
  - {name: chair_1, class: chair, instance_id: 3, position_m: [2, 2, 0],
     parts: [{shape: box, position_m: [0, 0, 0.25], size_m: [0.4, 0.4, 0.5]}]}
)";

}  // namespace

TEST(SceneSchema, MinimalSceneBuildsRoomAndObject) {
  auto cfg = snbv::config::loadText(kMinimal, "s.yaml", snbv::sim::sceneSchema());
  ASSERT_TRUE(cfg) << cfg.error().message();
  auto scene = snbv::sim::buildScene(cfg.value(), ".");
  ASSERT_TRUE(scene) << scene.error();
  // floor, ceiling, four walls, the chair; 12 triangles each.
  ASSERT_EQ(scene->objects.size(), 7u);
  EXPECT_EQ(scene->triangles.size(), 7u * 12u);
  EXPECT_EQ(scene->objects.back().class_id, snbv::classId("chair").value());
  EXPECT_NEAR(scene->objects.back().bounds_W.max().z(), 0.5, 1e-6);
}

TEST(SceneSchema, RejectsUnknownClassDuplicateIdsAndBadTargets) {
  std::string y = kMinimal;
  EXPECT_NE(
      loadError(y + "  - {name: x, class: sofa, instance_id: 4, parts: [{shape: sphere, radius_m: 0.1}]}\n")
          .find("not a known choice"),
      std::string::npos);
  EXPECT_NE(loadError(y + "  - {name: x, class: chair, instance_id: 3, position_m: [1,1,0], "
                          "parts: [{shape: sphere, radius_m: 0.1}]}\n")
                .find("is used twice"),
            std::string::npos);
  EXPECT_NE(loadError(y + "targets: [{class: person, instance_id: 3, position_m: [2, 2, 0.2]}]\n")
                .find("is a chair, not a person"),
            std::string::npos);
  EXPECT_NE(loadError(y + "targets: [{class: chair, instance_id: 3, position_m: [3, 3, 0.2]}]\n")
                .find("outside its bounds"),
            std::string::npos);
  EXPECT_NE(loadError(y + "  - {name: x, class: chair, instance_id: 5, parts: [{shape: box}]}\n")
                .find("a box needs size_m > 0"),
            std::string::npos);
  EXPECT_NE(loadError(y + "  - {name: x, class: chair, instance_id: 5, position_m: [5, 1, 0], "
                          "parts: [{shape: sphere, radius_m: 0.1}]}\n")
                .find("reaches outside the room"),
            std::string::npos);
  EXPECT_NE(loadError(y + "  - {name: x, class: chair, parts: [{shape: sphere, radius_m: 0.1}]}\n")
                .find("instance_id >= 1"),
            std::string::npos);
}

// Issue 16: a start pose inside an obstacle passed --check and collided at t = 0. It is
// refused when the scene is built, naming the object.
TEST(SceneSchema, StartInsideAnObjectIsRefused) {
  std::string y = kMinimal;
  y.replace(y.find("position_m: [1, 1, 1]"), 21, "position_m: [2, 2, 0.3]");  // inside chair_1's box
  auto cfg = snbv::config::loadText(y, "s.yaml", snbv::sim::sceneSchema());
  ASSERT_TRUE(cfg) << cfg.error().message();
  auto scene = snbv::sim::buildScene(cfg.value(), ".");
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().find("start position (2, 2, 0.3) m is inside object 'chair_1'"), std::string::npos)
      << scene.error();
  // Just outside it: accepted.
  y.replace(y.find("position_m: [2, 2, 0.3]"), 23, "position_m: [2, 2, 0.6]");
  auto above = snbv::config::loadText(y, "s.yaml", snbv::sim::sceneSchema());
  ASSERT_TRUE(above);
  EXPECT_TRUE(snbv::sim::buildScene(above.value(), "."));
}

TEST(Scene, PrimitiveSignedDistanceIsExact) {
  snbv::sim::ScenePrimitive p;
  p.part.shape = snbv::sim::Shape::kCapsule;
  p.part.radius_m = 0.1;
  p.part.length_m = 1.0;
  p.T_W_P.translation() = Eigen::Vector3d(1, 2, 3);
  EXPECT_NEAR(snbv::sim::signedDistance(p, {1.5, 2, 3}), 0.4, 1e-12);
  EXPECT_NEAR(snbv::sim::signedDistance(p, {1, 2, 4.0}), 0.4, 1e-12);
  EXPECT_NEAR(snbv::sim::signedDistance(p, {1, 2, 3}), -0.1, 1e-12);
}

TEST(Scene, ObjMeshIsLoaded) {
  const std::string dir = ::testing::TempDir();
  FILE* f = std::fopen((dir + "/tri.obj").c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", f);
  std::fclose(f);
  snbv::sim::SceneConfig cfg;
  snbv::sim::ObjectConfig o;
  o.name = "mesh";
  o.class_name = "tv";
  o.instance_id = 1;
  o.position_m = {1, 1, 1};
  snbv::sim::PartConfig part;
  part.shape = snbv::sim::Shape::kMesh;
  part.mesh = "tri.obj";
  part.scale = 0.5;
  o.parts.push_back(part);
  cfg.objects.push_back(o);
  auto scene = snbv::sim::buildScene(cfg, dir);
  ASSERT_TRUE(scene) << scene.error();
  EXPECT_NEAR(scene->objects.back().bounds_W.max().x(), 1.5, 1e-6);
  cfg.objects[0].parts[0].mesh = "missing.obj";
  auto bad = snbv::sim::buildScene(cfg, dir);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("cannot open mesh"), std::string::npos);
  // Issue 16: mesh paths stay inside the scene folder (they read /etc/passwd and /dev/zero).
  for (const char* outside : {"../tri.obj", "/etc/passwd", "sub/../../tri.obj", "/dev/zero"}) {
    cfg.objects[0].parts[0].mesh = outside;
    auto out = snbv::sim::buildScene(cfg, dir);
    ASSERT_FALSE(out) << outside;
    EXPECT_NE(out.error().find("scene folder"), std::string::npos) << out.error();
  }
  const std::string link = dir + "/zero.obj";
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink("/dev/zero", link.c_str()), 0);
  cfg.objects[0].parts[0].mesh = "zero.obj";  // inside by name, outside by link
  auto linked = snbv::sim::buildScene(cfg, dir);
  ASSERT_FALSE(linked);
  EXPECT_NE(linked.error().find("leads out of the scene folder"), std::string::npos) << linked.error();
  ::unlink(link.c_str());
  ASSERT_EQ(::mkfifo(link.c_str(), 0600), 0);  // inside, but no regular file: refused, never blocks
  auto fifo = snbv::sim::buildScene(cfg, dir);
  ASSERT_FALSE(fifo);
  EXPECT_NE(fifo.error().find("is not a regular file (a FIFO)"), std::string::npos) << fifo.error();
  ::unlink(link.c_str());
}

namespace {
const char* const kShipped[] = {"collapsed_room", "kitchen_dining", "kitchen_dining_multi",
                                "warehouse_aisles", "apartment_rooms"};
}

TEST(ShippedScenes, LoadWithTargetsAndAFreeStartPose) {
  for (const char* name : kShipped) {
    auto scene = snbv::sim::loadScene(snbv::sim::scenePath(kScenes, name));
    ASSERT_TRUE(scene) << name << ": " << scene.error();
    EXPECT_EQ(scene->name, name);
    EXPECT_FALSE(scene->truth.empty()) << name;
    EXPECT_GT(scene->triangles.size(), 500u) << name;
    double clearance = 1e9;
    for (const auto& prim : scene->primitives) {
      clearance = std::min(clearance, snbv::sim::signedDistance(prim, scene->start_p_W));
    }
    EXPECT_GT(clearance, 0.5) << name << ": the start pose is too close to an obstacle";
    for (const auto& t : scene->truth) {
      Eigen::AlignedBox3d inner = scene->objects[t.object].bounds_W;  // to 1 cm: parts touch the floor
      inner.min() += Eigen::Vector3d::Constant(0.01);
      inner.max() -= Eigen::Vector3d::Constant(0.01);
      EXPECT_TRUE(t.roi_W.contains(inner)) << name;
      EXPECT_TRUE(scene->room_W.contains(t.roi_W)) << name;
    }
  }
}

TEST(ShippedScenes, PaperScenesHaveThePapersRoomsAndTargets) {
  auto cr = snbv::sim::loadScene(snbv::sim::scenePath(kScenes, "collapsed_room"));
  auto kd = snbv::sim::loadScene(snbv::sim::scenePath(kScenes, "kitchen_dining"));
  auto km = snbv::sim::loadScene(snbv::sim::scenePath(kScenes, "kitchen_dining_multi"));
  ASSERT_TRUE(cr && kd && km);
  EXPECT_TRUE(cr->room_W.sizes().isApprox(Eigen::Vector3d(10, 10, 2.5)));
  EXPECT_TRUE(kd->room_W.sizes().isApprox(Eigen::Vector3d(16, 10, 3.5)));
  EXPECT_EQ(cr->target_classes, std::vector<snbv::ClassId>{snbv::classId("person").value()});
  EXPECT_EQ(kd->target_classes, std::vector<snbv::ClassId>{snbv::classId("person").value()});
  EXPECT_EQ(km->target_classes, (std::vector<snbv::ClassId>{snbv::classId("refrigerator").value(),
                                                            snbv::classId("sink").value()}));
  EXPECT_EQ(kd->objects.size(), km->objects.size());  // the same room
}
