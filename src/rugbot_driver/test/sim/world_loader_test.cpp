// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rugbot_driver/sim/world_loader.h"

namespace rugbot_driver {
namespace sim {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("rugbot_world_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const Body* find(const World& w, const std::string& name) {
  for (const auto& b : w.bodies)
    if (b.name == name) return &b;
  return nullptr;
}

TEST(WorldLoader, ReadsModelsIncludesPosesAndVictimPlugins) {
  std::vector<std::string> warnings;
  const World w = loadWorld(std::string(RUGBOT_WORLDS_DIR) + "/test/wall.world", &warnings);
  EXPECT_EQ(w.name, "wall");
  const Body* wall = find(w, "wall::link::collision");
  ASSERT_NE(wall, nullptr);
  EXPECT_EQ(wall->shape.type, Shape::Type::Box);
  EXPECT_NEAR(wall->pose.translation().x(), 2.30, 1e-9);
  EXPECT_NEAR(wall->shape.size.y(), 4.0, 1e-9);
  EXPECT_NEAR(wall->surface.temperature, 20.0, 1e-9);
  ASSERT_EQ(w.victims.size(), 1u);
  const Victim& v = w.victims[0];
  EXPECT_EQ(v.id, 1);
  EXPECT_EQ(v.name, "victim_left");
  // The include's plugin overrides the model's defaults.
  EXPECT_DOUBLE_EQ(v.temperature, 35.0);
  EXPECT_DOUBLE_EQ(v.motion, 0.05);
  EXPECT_DOUBLE_EQ(v.period, 1.5);
  EXPECT_DOUBLE_EQ(v.co2, 2000.0);
  const Body* head = find(w, "victim_left::head::collision");
  ASSERT_NE(head, nullptr);
  EXPECT_EQ(head->shape.type, Shape::Type::Sphere);
  EXPECT_EQ(head->victim, 0);
  EXPECT_NEAR(head->surface.temperature, 35.0, 1e-9);
  EXPECT_NEAR(head->pose.translation().x(), 1.33, 1e-9);
  EXPECT_NEAR(head->pose.translation().z(), 0.12, 1e-9);
  EXPECT_NEAR(head->surface.color.x(), 0.90f, 1e-6);
}

TEST(WorldLoader, LoadsEveryArenaWithThreeDifferentVictims) {
  int arenas = 0;
  for (const auto& entry : fs::directory_iterator(RUGBOT_WORLDS_DIR)) {
    if (entry.path().extension() != ".world") continue;
    SCOPED_TRACE(entry.path().string());
    std::vector<std::string> warnings;
    const World w = loadWorld(entry.path().string(), &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    ASSERT_GE(w.victims.size(), 3u);
    bool temperatures_differ = false, motions_differ = false, co2_differs = false;
    for (const auto& v : w.victims) {
      temperatures_differ |= v.temperature != w.victims[0].temperature;
      motions_differ |= v.motion != w.victims[0].motion;
      co2_differs |= v.co2 != w.victims[0].co2;
    }
    EXPECT_TRUE(temperatures_differ && motions_differ && co2_differs);
    ++arenas;
  }
  EXPECT_GE(arenas, 3);
}

TEST(WorldLoader, RefusesMalformedXmlWithLineAndReason) {
  const std::string p = writeTemp("broken.world", "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\">\n<world name=\"x\">\n<model name=\"a\">\n</world></sdf>\n");
  try {
    loadWorld(p, nullptr);
    FAIL() << "a broken file must be refused";
  } catch (const WorldError& e) {
    EXPECT_EQ(e.file(), p);
    EXPECT_EQ(e.line(), 4) << "tinyxml2 names the element left open";
    EXPECT_NE(e.reason().find("XML"), std::string::npos) << e.what();
  }
}

TEST(WorldLoader, RefusesABadValueWithItsLine) {
  const std::string p = writeTemp("badpose.world",
                                  "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\">\n<world name=\"x\">\n"
                                  "<model name=\"a\"><static>true</static>\n<pose>1 2</pose>\n"
                                  "<link name=\"l\"><collision name=\"c\"><geometry><box><size>1 1 1</size></box>"
                                  "</geometry></collision></link></model>\n</world></sdf>\n");
  try {
    loadWorld(p, nullptr);
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_EQ(e.line(), 5) << e.what();
    EXPECT_NE(std::string(e.what()).find("pose"), std::string::npos) << e.what();
  }
}

TEST(WorldLoader, RefusesMissingFilesMeshesAndModels) {
  EXPECT_THROW(loadWorld("/nonexistent/arena.world", nullptr), WorldError);
  const std::string mesh = writeTemp("nomesh.world",
                                     "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><world name=\"x\"><model name=\"m\">"
                                     "<static>true</static><link name=\"l\"><collision name=\"c\"><geometry><mesh>"
                                     "<uri>meshes/missing.stl</uri></mesh></geometry></collision></link></model>"
                                     "</world></sdf>\n");
  try {
    loadWorld(mesh, nullptr);
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.stl"), std::string::npos) << e.what();
  }
  const std::string model = writeTemp("nomodel.world",
                                      "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><world name=\"x\"><include>"
                                      "<uri>model://no_such_model</uri></include></world></sdf>\n");
  EXPECT_THROW(loadWorld(model, nullptr), WorldError);
}

TEST(WorldLoader, SkipsUnsupportedElementsWithOneWarningEach) {
  const std::string p = writeTemp(
      "unsupported.world",
      "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><world name=\"x\">"
      "<light name=\"sun\" type=\"directional\"/><light name=\"lamp\" type=\"point\"/>"
      "<model name=\"m\"><static>true</static><link name=\"l\">"
      "<collision name=\"a\"><geometry><capsule><radius>0.1</radius><length>1</length></capsule></geometry></collision>"
      "<collision name=\"b\"><geometry><capsule><radius>0.1</radius><length>1</length></capsule></geometry></collision>"
      "<collision name=\"c\"><geometry><box><size>1 1 1</size></box></geometry></collision>"
      "</link></model></world></sdf>\n");
  std::vector<std::string> warnings;
  const World w = loadWorld(p, &warnings);
  EXPECT_EQ(w.bodies.size(), 1u);
  ASSERT_EQ(warnings.size(), 2u);
  bool capsule = false, light = false;
  for (const auto& s : warnings) {
    capsule |= s.find("<capsule>") != std::string::npos && s.find("2 in all") != std::string::npos;
    light |= s.find("<light>") != std::string::npos;
  }
  EXPECT_TRUE(capsule) << warnings[0] << " | " << warnings[1];
  EXPECT_TRUE(light);
}

TEST(WorldLoader, LoadsMeshesThroughAssimp) {
  // A unit tetrahedron as ASCII STL, scaled by 2 in the SDF.
  const std::string stl = writeTemp("tetra.stl",
                                    "solid t\n"
                                    "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                                    "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                                    "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
                                    "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                                    "endsolid t\n");
  const std::string p = writeTemp("mesh.world",
                                  "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><world name=\"x\"><model name=\"m\">"
                                  "<static>true</static><link name=\"l\"><collision name=\"c\"><geometry><mesh>"
                                  "<uri>tetra.stl</uri><scale>2 2 2</scale></mesh></geometry></collision></link></model>"
                                  "</world></sdf>\n");
  const World w = loadWorld(p, nullptr);
  ASSERT_EQ(w.bodies.size(), 1u);
  EXPECT_EQ(w.bodies[0].shape.type, Shape::Type::Mesh);
  EXPECT_EQ(w.bodies[0].shape.triangles.size(), 4u);
  float max_x = 0;
  for (const auto& v : w.bodies[0].shape.vertices) max_x = std::max(max_x, v.x());
  EXPECT_FLOAT_EQ(max_x, 2.0f);
}

}  // namespace
}  // namespace sim
}  // namespace rugbot_driver
