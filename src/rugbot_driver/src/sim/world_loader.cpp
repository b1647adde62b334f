// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/sim/world_loader.h"

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sdf/sdf.hh>
#include <tinyxml2.h>

namespace fs = std::filesystem;

namespace rugbot_driver {
namespace sim {

WorldError::WorldError(const std::string& file, int line, const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + reason),
      file_(file), line_(line), reason_(reason) {}

namespace {

Eigen::Isometry3d toEigen(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  t.linear() = Eigen::Quaterniond(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z())
                   .normalized().toRotationMatrix();
  return t;
}

/** Collects one warning per kind of skipped element, with a count. */
class SkipLog {
 public:
  void skip(const std::string& what, const std::string& where) {
    auto& e = entries_[what];
    if (e.count++ == 0) e.first = where;
  }
  void flush(const std::string& file, std::vector<std::string>* out) const {
    if (!out) return;
    for (const auto& [what, e] : entries_) {
      std::ostringstream s;
      s << file << ": " << what << " is not simulated and was skipped (first at " << e.first;
      if (e.count > 1) s << ", " << e.count << " in all";
      s << ")";
      out->push_back(s.str());
    }
  }

 private:
  struct Entry {
    int count = 0;
    std::string first;
  };
  std::map<std::string, Entry> entries_;
};

/** Reads `<name>` below a plugin element as a double, keeping `fallback` when it is absent. */
double pluginValue(const sdf::ElementPtr& plugin, const char* name, double fallback) {
  if (!plugin->HasElement(name)) return fallback;
  return plugin->GetElement(name)->Get<double>();
}

/** `<surface><friction><ode><mu>` of a collision (libsdformat 12 has no accessor for it). */
double frictionOf(const sdf::ElementPtr& collision, double fallback) {
  sdf::ElementPtr e = collision;
  for (const char* name : {"surface", "friction", "ode", "mu"}) {
    if (!e || !e->HasElement(name)) return fallback;
    e = e->GetElement(name);
  }
  const double mu = e->Get<double>();
  return mu >= 0.0 ? mu : fallback;
}

struct ModelPlugins {
  bool victim = false;
  bool thermal = false;
  Victim victim_data;
  double temperature = 20.0;
};

class Loader {
 public:
  Loader(const std::string& path, const WorldLoaderOptions& options)
      : path_(path), options_(options) {}

  World load(std::vector<std::string>* warnings);

 private:
  void checkXml();
  void addModel(const sdf::Model& model, const Eigen::Isometry3d& parent, const ModelPlugins* inherited,
                World* world);
  ModelPlugins readPlugins(const sdf::Model& model, const std::string& where);
  bool readShape(const sdf::Geometry& geometry, const std::string& where, Shape* shape);
  void loadMesh(const sdf::Mesh& mesh, const std::string& where, Shape* shape);
  std::string resolveUri(const std::string& uri, const std::string& relative_to) const;
  std::vector<std::string> modelPaths() const;

  std::string path_;
  WorldLoaderOptions options_;
  SkipLog skipped_;
};

void Loader::checkXml() {
  // libsdformat reports XML syntax errors without a line; tinyxml2 (its own parser) has it.
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError err = doc.LoadFile(path_.c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
    throw WorldError(path_, 0, "cannot open the file");
  if (err != tinyxml2::XML_SUCCESS) {
    std::string reason = doc.ErrorStr() ? doc.ErrorStr() : "XML error";
    throw WorldError(path_, doc.ErrorLineNum(), "not well-formed XML: " + reason);
  }
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "sdf")
    throw WorldError(path_, doc.RootElement() ? doc.RootElement()->GetLineNum() : 0,
                     "the root element is not <sdf>");
}

std::vector<std::string> Loader::modelPaths() const {
  std::vector<std::string> paths;
  // models/ beside the world, or one folder up (worlds/test/x.world uses worlds/models).
  const fs::path dir = fs::absolute(path_).parent_path();
  for (const fs::path& d : {dir / "models", dir.parent_path() / "models"})
    if (fs::is_directory(d)) paths.push_back(d.string());
  for (const auto& p : options_.model_paths) paths.push_back(p);
  if (const char* env = std::getenv("GAZEBO_MODEL_PATH")) {
    std::stringstream s(env);
    std::string item;
    while (std::getline(s, item, ':'))
      if (!item.empty()) paths.push_back(item);
  }
  return paths;
}

std::string Loader::resolveUri(const std::string& uri, const std::string& relative_to) const {
  const std::string model_scheme = "model://";
  const std::string file_scheme = "file://";
  if (uri.compare(0, model_scheme.size(), model_scheme) == 0) {
    const std::string rest = uri.substr(model_scheme.size());
    for (const auto& dir : modelPaths()) {
      const fs::path candidate = fs::path(dir) / rest;
      if (fs::exists(candidate)) return candidate.string();
    }
    return "";
  }
  fs::path p = uri.compare(0, file_scheme.size(), file_scheme) == 0 ? uri.substr(file_scheme.size()) : uri;
  if (p.is_relative()) p = fs::path(relative_to).parent_path() / p;
  return fs::exists(p) ? p.string() : "";
}

void Loader::loadMesh(const sdf::Mesh& mesh, const std::string& where, Shape* shape) {
  const std::string from = mesh.FilePath().empty() ? path_ : mesh.FilePath();
  const std::string file = resolveUri(mesh.Uri(), from);
  if (file.empty()) throw WorldError(path_, 0, where + ": mesh '" + mesh.Uri() + "' not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->mNumMeshes)
    throw WorldError(path_, 0, where + ": mesh '" + file + "' cannot be read: " + importer.GetErrorString());
  const auto s = mesh.Scale();
  shape->type = Shape::Type::Mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(shape->vertices.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      shape->vertices.emplace_back(p.x * s.X(), p.y * s.Y(), p.z * s.Z());
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by Triangulate
      shape->triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
    }
  }
  if (shape->triangles.empty()) throw WorldError(path_, 0, where + ": mesh '" + file + "' has no triangles");
}

bool Loader::readShape(const sdf::Geometry& geometry, const std::string& where, Shape* shape) {
  switch (geometry.Type()) {
    case sdf::GeometryType::BOX: {
      const auto sz = geometry.BoxShape()->Size();
      shape->type = Shape::Type::Box;
      shape->size = Eigen::Vector3d(sz.X(), sz.Y(), sz.Z());
      if (!(shape->size.minCoeff() > 0.0)) throw WorldError(path_, 0, where + ": box size must be positive");
      return true;
    }
    case sdf::GeometryType::CYLINDER:
      shape->type = Shape::Type::Cylinder;
      shape->radius = geometry.CylinderShape()->Radius();
      shape->length = geometry.CylinderShape()->Length();
      if (!(shape->radius > 0.0 && shape->length > 0.0))
        throw WorldError(path_, 0, where + ": cylinder radius and length must be positive");
      return true;
    case sdf::GeometryType::SPHERE:
      shape->type = Shape::Type::Sphere;
      shape->radius = geometry.SphereShape()->Radius();
      if (!(shape->radius > 0.0)) throw WorldError(path_, 0, where + ": sphere radius must be positive");
      return true;
    case sdf::GeometryType::PLANE: {
      const auto n = geometry.PlaneShape()->Normal();
      shape->type = Shape::Type::Plane;
      shape->normal = Eigen::Vector3d(n.X(), n.Y(), n.Z()).normalized();
      return true;
    }
    case sdf::GeometryType::MESH:
      loadMesh(*geometry.MeshShape(), where, shape);
      return true;
    case sdf::GeometryType::EMPTY:
      return false;
    default: {
      const sdf::ElementPtr el = geometry.Element();
      std::string kind = "geometry";
      if (el && el->GetFirstElement()) kind = el->GetFirstElement()->GetName();
      skipped_.skip("<" + kind + "> geometry", where);
      return false;
    }
  }
}

ModelPlugins Loader::readPlugins(const sdf::Model& model, const std::string& where) {
  ModelPlugins out;
  const sdf::ElementPtr el = model.Element();
  if (!el || !el->HasElement("plugin")) return out;
  for (sdf::ElementPtr p = el->GetElement("plugin"); p; p = p->GetNextElement("plugin")) {
    const std::string filename = p->Get<std::string>("filename");
    if (filename == "rugbot_victim") {
      out.victim = true;
      out.victim_data.temperature = pluginValue(p, "temperature", 36.5);
      out.victim_data.motion = pluginValue(p, "motion", 0.0);
      out.victim_data.period = pluginValue(p, "period", 2.0);
      out.victim_data.co2 = pluginValue(p, "co2", 0.0);
      if (!(out.victim_data.period > 0.0) || !(out.victim_data.motion >= 0.0) || !(out.victim_data.co2 >= 0.0))
        throw WorldError(path_, p->LineNumber().value_or(0),
                         where + ": victim <period> must be > 0, <motion> and <co2> >= 0");
      out.temperature = out.victim_data.temperature;
    } else if (filename == "rugbot_thermal") {
      out.thermal = true;
      out.temperature = pluginValue(p, "temperature", 20.0);
    } else {
      skipped_.skip("plugin '" + filename + "'", where);
    }
  }
  return out;
}

void Loader::addModel(const sdf::Model& model, const Eigen::Isometry3d& parent,
                      const ModelPlugins* inherited, World* world) {
  ignition::math::Pose3d raw;
  model.SemanticPose().Resolve(raw);  // relative to the parent frame
  const Eigen::Isometry3d model_pose = parent * toEigen(raw);
  const std::string name = model.Name();

  ModelPlugins plugins = readPlugins(model, name);
  if (!plugins.victim && !plugins.thermal && inherited) plugins = *inherited;
  int victim_index = -1;
  if (plugins.victim && (!inherited || !inherited->victim)) {
    Victim v = plugins.victim_data;
    v.name = name;
    v.id = static_cast<int>(world->victims.size()) + 1;
    v.position = model_pose.translation();
    world->victims.push_back(v);
    victim_index = static_cast<int>(world->victims.size()) - 1;
  } else if (plugins.victim) {
    victim_index = static_cast<int>(world->victims.size()) - 1;
  }
  if (!model.Static()) skipped_.skip("dynamics of non-static models (they stay where they are)", name);
  if (model.JointCount() > 0) skipped_.skip("<joint>", name);

  for (uint64_t i = 0; i < model.LinkCount(); ++i) {
    const sdf::Link* link = model.LinkByIndex(i);
    ignition::math::Pose3d link_raw;
    link->SemanticPose().Resolve(link_raw, "__model__");
    const Eigen::Isometry3d link_pose = model_pose * toEigen(link_raw);

    Eigen::Vector3f color(0.6f, 0.6f, 0.6f);
    for (uint64_t v = 0; v < link->VisualCount(); ++v) {
      const sdf::Material* m = link->VisualByIndex(v)->Material();
      if (!m) continue;
      const auto d = m->Diffuse();
      color = Eigen::Vector3f(d.R(), d.G(), d.B());
      break;
    }
    for (uint64_t c = 0; c < link->CollisionCount(); ++c) {
      const sdf::Collision* col = link->CollisionByIndex(c);
      Body body;
      body.name = name + "::" + link->Name() + "::" + col->Name();
      if (!readShape(*col->Geom(), body.name, &body.shape)) continue;
      ignition::math::Pose3d col_raw;
      col->SemanticPose().Resolve(col_raw);  // relative to the link
      body.pose = link_pose * toEigen(col_raw);
      body.surface.color = color;
      body.surface.temperature = (plugins.victim || plugins.thermal) ? plugins.temperature
                                                                     : world->ambient_temperature;
      body.surface.friction = frictionOf(col->Element(), body.surface.friction);
      body.victim = victim_index;
      world->bodies.push_back(std::move(body));
    }
  }
  for (uint64_t i = 0; i < model.ModelCount(); ++i)
    addModel(*model.ModelByIndex(i), model_pose, (plugins.victim || plugins.thermal) ? &plugins : nullptr, world);
}

World Loader::load(std::vector<std::string>* warnings) {
  checkXml();

  sdf::ParserConfig config;
  for (const auto& dir : modelPaths()) config.AddURIPath("model://", dir);
  sdf::Root root;
  sdf::Errors errors;
  std::ostringstream console;
  {
    // libsdformat prints the reason of a bad value to its console, not into the error; capture it.
    static std::mutex console_mutex;
    std::lock_guard<std::mutex> lock(console_mutex);
    auto& stream = sdf::Console::Instance()->GetMsgStream();
    std::ostream* previous = stream.GetStream();
    stream.SetStream(&console);
    errors = root.Load(path_, config);
    stream.SetStream(previous);
  }
  const std::string details =
      std::regex_replace(console.str(), std::regex("\x1b\\[[0-9;]*m|Error \\[[^\\]]*\\] ?|\n"), " ");
  for (const auto& e : errors) {
    // Warnings about deprecated or unknown elements are not fatal; everything else is.
    if (e.Code() == sdf::ErrorCode::ELEMENT_DEPRECATED || e.Code() == sdf::ErrorCode::ELEMENT_INCORRECT_TYPE)
      continue;
    std::string reason = e.Message();
    if (!details.empty() && details.find_first_not_of(' ') != std::string::npos)
      reason += " (" + std::regex_replace(details, std::regex("^ +| +$| {2,}"), "") + ")";
    throw WorldError(e.FilePath().value_or(path_), e.LineNumber().value_or(0), reason);
  }
  if (root.WorldCount() == 0) throw WorldError(path_, 0, "the file has no <world>");

  const sdf::World* w = root.WorldByIndex(0);
  World world;
  world.name = w->Name();
  world.file = path_;
  if (const sdf::ElementPtr el = w->Element(); el && el->HasElement("plugin")) {
    for (sdf::ElementPtr p = el->GetElement("plugin"); p; p = p->GetNextElement("plugin")) {
      if (p->Get<std::string>("filename") != "rugbot_world") {
        skipped_.skip("world plugin '" + p->Get<std::string>("filename") + "'", world.name);
        continue;
      }
      world.ambient_temperature = pluginValue(p, "ambient_temperature", world.ambient_temperature);
      world.co2_background = pluginValue(p, "co2_background", world.co2_background);
      if (p->HasElement("robot_start"))
        world.robot_start = toEigen(p->GetElement("robot_start")->Get<ignition::math::Pose3d>());
    }
  }
  if (w->LightCount() > 0) skipped_.skip("<light>", world.name);
  if (w->ActorCount() > 0) skipped_.skip("<actor>", world.name);
  for (uint64_t i = 0; i < w->ModelCount(); ++i) addModel(*w->ModelByIndex(i), Eigen::Isometry3d::Identity(), nullptr, &world);
  if (world.bodies.empty()) throw WorldError(path_, 0, "the world has no collision geometry the simulator can use");
  skipped_.flush(path_, warnings);
  return world;
}

}  // namespace

World loadWorld(const std::string& path, std::vector<std::string>* warnings, const WorldLoaderOptions& options) {
  return Loader(path, options).load(warnings);
}

}  // namespace sim
}  // namespace rugbot_driver
