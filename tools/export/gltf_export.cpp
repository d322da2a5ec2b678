#include "gltf_export.h"

#include "sim/colour_space.h"

#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <sstream>

namespace chromocap::exporting {
namespace {

constexpr double kMetresPerMm = 1e-3;

// Appends raw little-endian data to the single buffer as its own 4-byte aligned view.
int addView(tinygltf::Model& m, const void* data, std::size_t bytes, int target) {
  auto& buffer = m.buffers[0].data;
  while (buffer.size() % 4) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  m.bufferViews.push_back(view);
  return static_cast<int>(m.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& m, int view, int componentType, std::size_t count, int type,
                std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = componentType;
  a.count = count;
  a.type = type;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size() - 1);
}

int addVec3(tinygltf::Model& m, const std::vector<Vec3f>& v, double scale, bool bounds) {
  std::vector<float> flat;
  std::vector<double> lo(3, 1e300), hi(3, -1e300);
  for (const Vec3f& p : v)
    for (int c = 0; c < 3; ++c) {
      const float x = static_cast<float>(p[c] * scale);
      flat.push_back(x);
      lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], double(x));
      hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], double(x));
    }
  const int view = addView(m, flat.data(), flat.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
  return bounds ? addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, v.size(), TINYGLTF_TYPE_VEC3, lo, hi)
                : addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, v.size(), TINYGLTF_TYPE_VEC3);
}

void setTransform(tinygltf::Node& node, const Eigen::Isometry3f& t) {
  const Eigen::Quaternionf r(Mat3f(t.linear()));
  const Vec3f x = t.translation() * static_cast<float>(kMetresPerMm);
  node.translation = {x.x(), x.y(), x.z()};
  node.rotation = {r.x(), r.y(), r.z(), r.w()};
}

tinygltf::Model buildModel(const HandRig& rig, const Garment& garment, const HandPose& pose,
                           const CameraIntrinsics& camera) {
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "chromocap export";
  m.buffers.emplace_back();
  for (int c = 0; c < kColourCount; ++c) {
    tinygltf::Material mat;
    mat.name = garment.colourNames[static_cast<std::size_t>(c)];
    const Vec3f linear = sim::srgb8ToLinear(garment.albedo[static_cast<std::size_t>(c)]);
    mat.pbrMetallicRoughness.baseColorFactor = {linear.x(), linear.y(), linear.z(), 1.0};
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 0.8;
    mat.doubleSided = false;
    m.materials.push_back(mat);
  }
  const auto local = rig.localTransforms(pose);
  for (int b = 0; b < kBoneCount; ++b) {
    const BoneMesh& bm = rig.boneMesh(b);
    tinygltf::Mesh mesh;
    mesh.name = boneName(b);
    const int positions = addVec3(m, bm.positions, kMetresPerMm, true);
    const int normals = addVec3(m, bm.normals, 1.0, false);
    for (int c = 0; c < kColourCount; ++c) {
      const auto& idx = bm.triangles[static_cast<std::size_t>(c)];
      if (idx.empty()) continue;
      const int view = addView(m, idx.data(), idx.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      tinygltf::Primitive prim;
      prim.attributes["POSITION"] = positions;
      prim.attributes["NORMAL"] = normals;
      prim.indices = addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, idx.size(), TINYGLTF_TYPE_SCALAR);
      prim.material = c;
      prim.mode = TINYGLTF_MODE_TRIANGLES;
      mesh.primitives.push_back(prim);
    }
    m.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = boneName(b);
    node.mesh = b;
    setTransform(node, local[static_cast<std::size_t>(b)]);
    m.nodes.push_back(node);
  }
  for (int b = 0; b < kBoneCount; ++b)
    if (parentBone(b) >= 0) m.nodes[static_cast<std::size_t>(parentBone(b))].children.push_back(b);

  tinygltf::Camera cam;
  cam.name = "camera";
  cam.type = "perspective";
  cam.perspective.yfov = 2.0 * std::atan(0.5 * camera.height / camera.fy);
  cam.perspective.aspectRatio = static_cast<double>(camera.width) / camera.height;
  cam.perspective.znear = 0.01;
  cam.perspective.zfar = 10.0;
  m.cameras.push_back(cam);
  tinygltf::Node camNode;
  camNode.name = "camera";
  camNode.camera = 0;
  m.nodes.push_back(camNode);

  tinygltf::Scene scene;
  scene.name = "chromocap";
  scene.nodes = {kPalmBone, static_cast<int>(m.nodes.size() - 1)};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  return m;
}

Result<std::vector<std::byte>> serialise(tinygltf::Model& m) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    return Result<std::vector<std::byte>>::error("tinygltf could not serialise the scene");
  const std::string s = out.str();
  std::vector<std::byte> bytes(s.size());
  std::memcpy(bytes.data(), s.data(), s.size());
  return bytes;
}

}  // namespace

Result<std::vector<std::byte>> posedGlb(const HandRig& rig, const Garment& garment,
                                        const HandPose& pose, const CameraIntrinsics& camera) {
  tinygltf::Model m = buildModel(rig, garment, pose, camera);
  return serialise(m);
}

Result<std::vector<std::byte>> animatedGlb(const HandRig& rig, const Garment& garment,
                                           std::span<const HandPose> poses,
                                           std::span<const double> times,
                                           const CameraIntrinsics& camera) {
  using R = Result<std::vector<std::byte>>;
  if (poses.empty()) return R::error("no poses to animate");
  if (times.size() != poses.size()) return R::error("one time per pose needed");
  for (std::size_t i = 1; i < times.size(); ++i)
    if (!(times[i] > times[i - 1])) return R::error("frame times must increase (frame " + std::to_string(i) + ")");
  tinygltf::Model m = buildModel(rig, garment, poses[0], camera);
  std::vector<float> t(times.begin(), times.end());
  const int view = addView(m, t.data(), t.size() * sizeof(float), 0);
  const int input = addAccessor(m, view, TINYGLTF_COMPONENT_TYPE_FLOAT, t.size(), TINYGLTF_TYPE_SCALAR,
                                {t.front()}, {t.back()});
  std::array<std::vector<float>, kBoneCount> rotations;
  std::vector<float> rootTranslation;
  Eigen::Quaternionf previous[kBoneCount];
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto local = rig.localTransforms(poses[i]);
    for (int b = 0; b < kBoneCount; ++b) {
      Eigen::Quaternionf r(Mat3f(local[static_cast<std::size_t>(b)].linear()));
      // Keep consecutive keys in one hemisphere so LINEAR (slerp) takes the short way.
      if (i > 0 && r.dot(previous[b]) < 0) r.coeffs() = -r.coeffs();
      previous[b] = r;
      auto& out = rotations[static_cast<std::size_t>(b)];
      out.insert(out.end(), {r.x(), r.y(), r.z(), r.w()});
    }
    const Vec3f x = local[kPalmBone].translation() * static_cast<float>(kMetresPerMm);
    rootTranslation.insert(rootTranslation.end(), {x.x(), x.y(), x.z()});
  }
  tinygltf::Animation anim;
  anim.name = "session";
  auto addChannel = [&](int node, const std::string& path, const std::vector<float>& values, int type) {
    const int v = addView(m, values.data(), values.size() * sizeof(float), 0);
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = addAccessor(m, v, TINYGLTF_COMPONENT_TYPE_FLOAT, poses.size(), type);
    sampler.interpolation = "LINEAR";
    anim.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(anim.samplers.size() - 1);
    channel.target_node = node;
    channel.target_path = path;
    anim.channels.push_back(channel);
  };
  addChannel(kPalmBone, "translation", rootTranslation, TINYGLTF_TYPE_VEC3);
  for (int b = 0; b < kBoneCount; ++b) addChannel(b, "rotation", rotations[static_cast<std::size_t>(b)], TINYGLTF_TYPE_VEC4);
  m.animations.push_back(anim);
  return serialise(m);
}

// ---- reading ------------------------------------------------------------------------------

namespace {

template <typename T>
Result<std::vector<T>> readAccessor(const tinygltf::Model& m, int index, int components) {
  using R = Result<std::vector<T>>;
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) return R::error("accessor " + std::to_string(index) + " missing");
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  const auto& data = m.buffers[static_cast<std::size_t>(v.buffer)].data;
  const std::size_t bytes = a.count * static_cast<std::size_t>(components) * sizeof(T);
  const std::size_t start = v.byteOffset + a.byteOffset;
  if (start + bytes > data.size() || bytes > v.byteLength) return R::error("accessor " + std::to_string(index) + " overruns its buffer");
  std::vector<T> out(a.count * static_cast<std::size_t>(components));
  std::memcpy(out.data(), data.data() + start, bytes);
  return out;
}

Eigen::Isometry3f nodeTransform(const tinygltf::Node& n) {
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  if (n.rotation.size() == 4)
    t.linear() = Eigen::Quaternionf(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]))
                     .normalized().toRotationMatrix();
  if (n.translation.size() == 3)
    t.translation() = Vec3f(float(n.translation[0]), float(n.translation[1]), float(n.translation[2])) / float(kMetresPerMm);
  return t;
}

HandPose poseOf(const HandModel& model, const std::array<Eigen::Isometry3f, kBoneCount>& local) {
  std::array<Mat3f, kBoneCount> r;
  for (int b = 0; b < kBoneCount; ++b) r[static_cast<std::size_t>(b)] = local[static_cast<std::size_t>(b)].linear();
  return poseFromLocalRotations(model, local[kPalmBone], r);
}

}  // namespace

Result<GlbContents> readGlb(std::span<const std::byte> bytes, const HandModel& model,
                            const std::string& sourceName) {
  using R = Result<GlbContents>;
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  if (!loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned int>(bytes.size())))
    return R::error(sourceName + ": not a readable glTF binary: " + err);
  // Bone nodes by name.
  std::array<int, kBoneCount> node;
  node.fill(-1);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    for (int b = 0; b < kBoneCount; ++b)
      if (m.nodes[i].name == boneName(b)) node[static_cast<std::size_t>(b)] = static_cast<int>(i);
  std::array<Eigen::Isometry3f, kBoneCount> local;
  for (int b = 0; b < kBoneCount; ++b) {
    if (node[static_cast<std::size_t>(b)] < 0) return R::error(sourceName + ": no node named '" + boneName(b) + "'");
    local[static_cast<std::size_t>(b)] = nodeTransform(m.nodes[static_cast<std::size_t>(node[static_cast<std::size_t>(b)])]);
  }
  GlbContents out;
  out.cameras = static_cast<int>(m.cameras.size());
  out.materials = static_cast<int>(m.materials.size());
  out.pose = poseOf(model, local);
  // World vertices from the static node hierarchy.
  std::array<Eigen::Isometry3f, kBoneCount> world;
  for (int b = 0; b < kBoneCount; ++b) {
    const int p = parentBone(b);
    world[static_cast<std::size_t>(b)] = p < 0 ? local[static_cast<std::size_t>(b)]
                                              : world[static_cast<std::size_t>(p)] * local[static_cast<std::size_t>(b)];
    const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(node[static_cast<std::size_t>(b)])];
    if (n.mesh < 0 || m.meshes[static_cast<std::size_t>(n.mesh)].primitives.empty()) continue;
    const auto& prim = m.meshes[static_cast<std::size_t>(n.mesh)].primitives[0];
    Result<std::vector<float>> pos = readAccessor<float>(m, prim.attributes.at("POSITION"), 3);
    if (!pos) return R::error(sourceName + ": " + pos.message());
    for (std::size_t i = 0; i + 2 < pos->size(); i += 3)
      out.worldVertices.push_back(world[static_cast<std::size_t>(b)] *
                                  (Vec3f((*pos)[i], (*pos)[i + 1], (*pos)[i + 2]) / float(kMetresPerMm)));
  }
  if (m.animations.empty()) return out;
  const tinygltf::Animation& anim = m.animations[0];
  std::size_t keys = 0;
  std::vector<std::array<Eigen::Isometry3f, kBoneCount>> frames;
  for (const tinygltf::AnimationChannel& ch : anim.channels) {
    const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(ch.sampler)];
    int bone = -1;
    for (int b = 0; b < kBoneCount; ++b)
      if (node[static_cast<std::size_t>(b)] == ch.target_node) bone = b;
    if (bone < 0) continue;
    if (out.times.empty()) {
      Result<std::vector<float>> t = readAccessor<float>(m, s.input, 1);
      if (!t) return R::error(sourceName + ": " + t.message());
      out.times.assign(t->begin(), t->end());
      keys = t->size();
      frames.assign(keys, local);
    }
    const int width = ch.target_path == "rotation" ? 4 : 3;
    Result<std::vector<float>> v = readAccessor<float>(m, s.output, width);
    if (!v) return R::error(sourceName + ": " + v.message());
    if (v->size() != keys * static_cast<std::size_t>(width)) return R::error(sourceName + ": animation keys disagree");
    for (std::size_t k = 0; k < keys; ++k) {
      const float* x = v->data() + k * static_cast<std::size_t>(width);
      auto& t = frames[k][static_cast<std::size_t>(bone)];
      if (width == 4) t.linear() = Eigen::Quaternionf(x[3], x[0], x[1], x[2]).normalized().toRotationMatrix();
      else t.translation() = Vec3f(x[0], x[1], x[2]) / float(kMetresPerMm);
    }
  }
  for (const auto& f : frames) out.animation.push_back(poseOf(model, f));
  return out;
}

}  // namespace chromocap::exporting
