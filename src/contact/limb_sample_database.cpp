#include "acyclic/contact/limb_sample_database.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <numeric>
#include <optional>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/progress.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/reachability/limb_self_collision.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/robot/kinematics.hpp"

namespace acyclic {

namespace {
constexpr char kMagic[8] = {'A', 'C', 'Y', 'S', 'M', 'P', 'D', 'B'};
constexpr std::uint32_t kVersion = 1;
constexpr double kPi = 3.14159265358979323846;

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ULL) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

std::uint64_t mortonCode(const octomap::OcTreeKey& k) {
  // Octomap's child index at each level is x | y << 1 | z << 2 (bits of the key at that
  // level): the code lists those 3-bit indices from the root down, so sorting by it is the
  // order of a depth-first traversal visiting children 0..7.
  std::uint64_t m = 0;
  for (int b = 15; b >= 0; --b) {
    m = (m << 3) | (static_cast<std::uint64_t>((k[0] >> b) & 1u)) |
        (static_cast<std::uint64_t>((k[1] >> b) & 1u) << 1) | (static_cast<std::uint64_t>((k[2] >> b) & 1u) << 2);
  }
  return m;
}

namespace {

// Little writer/reader of the binary cache payload (native byte order, documented as
// little-endian: every supported platform is).
struct Writer {
  std::string out;
  template <class T>
  void pod(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void doubles(const std::vector<double>& v) { out.append(reinterpret_cast<const char*>(v.data()), v.size() * 8); }
};

struct Reader {
  const std::string& in;
  std::size_t pos;
  std::size_t end;
  const std::string& source;
  void need(std::size_t n, const char* what) {
    if (n > end - pos) throw Error(source + ": truncated sample database (reading " + what + ")");
  }
  template <class T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, in.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  void doubles(std::vector<double>& v, std::size_t n, const char* what) {
    if (n > (end - pos) / 8) throw Error(source + ": truncated sample database (reading " + what + ")");
    v.resize(n);
    std::memcpy(v.data(), in.data() + pos, n * 8);
    pos += n * 8;
  }
};

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}
}  // namespace

LimbSampleDatabase::LimbSampleDatabase() = default;
LimbSampleDatabase::~LimbSampleDatabase() = default;
LimbSampleDatabase::LimbSampleDatabase(LimbSampleDatabase&&) noexcept = default;
LimbSampleDatabase& LimbSampleDatabase::operator=(LimbSampleDatabase&&) noexcept = default;

LimbSampleDatabase LimbSampleDatabase::build(const RobotDescription& d, int limbIndex,
                                             const SampleDatabaseParameters& p) {
  if (p.samples <= 0)
    throw InputError("", "samples", "expected a number of samples > 0, got " + std::to_string(p.samples));
  if (!(p.resolution > 0) || !std::isfinite(p.resolution))
    throw InputError("", "resolution", "expected an octree resolution > 0 (m), got " + std::to_string(p.resolution));
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  const RobotModel& model = d.model;
  LimbSampleDatabase db;
  db.limbName_ = limb.name;
  db.limbIndex_ = limbIndex;
  db.key_ = sampleDatabaseKey(d, limbIndex, p);
  db.seed_ = p.seed;
  db.resolution_ = p.resolution;

  LimbChain chain(model, limb);
  db.nj_ = chain.size();
  chain.setBase(chain.X_PL().inverse());  // world = limb-root frame L
  RobotData data(model);
  VecX q = d.defaultConfiguration();
  const LimbSelfCollisionModel collisionModel(d, limbIndex, q, MeshTest::Exact, hullsFor(p.hulls, d));
  LimbSelfCollisionData collision(collisionModel);
  const bool checkCollision = p.selfCollision && collisionModel.pairCount() > 0;
  LimbVector lo(chain.size()), hi(chain.size()), ql(chain.size());
  for (int i = 0; i < chain.size(); ++i) {
    lo[i] = std::isfinite(chain.lower()[i]) ? chain.lower()[i] : -kPi;
    hi[i] = std::isfinite(chain.upper()[i]) ? chain.upper()[i] : kPi;
  }
  const auto N = static_cast<std::size_t>(p.samples);
  db.q_.reserve(N * db.nj_);
  db.pos_.reserve(3 * N);
  db.rot_.reserve(4 * N);
  db.manip_.reserve(N);
  db.jjt_.reserve(6 * N);
  Rng rng(p.seed);
  std::optional<ProgressStage> progress;
  if (p.progress) progress.emplace("samples " + limb.name, static_cast<double>(p.samples));
  const long maxAttempts = std::max<long>(p.samples, p.samples * std::max<long>(1, p.maxAttemptsFactor));
  LimbJacobian J;
  while (db.manip_.size() < N) {
    if (db.attempts_ >= maxAttempts)
      throw Error(d.file + ": limb '" + limb.name + "': only " + std::to_string(db.manip_.size()) + " of " +
                  std::to_string(db.attempts_) + " sampled configurations are free of self-collision (" +
                  std::to_string(p.samples) + " wanted)");
    if ((db.attempts_ & 15) == 0 && p.stop()) {
      if (progress) progress->finish(false);
      throw Interrupted("samples " + limb.name + ": stopped after " + std::to_string(db.manip_.size()) + " samples");
    }
    ++db.attempts_;
    for (int i = 0; i < chain.size(); ++i) ql[i] = rng.uniform(lo[i], hi[i]);
    if (checkCollision) {
      chain.set(ql, q);
      forwardKinematics(model, data, q);
      if (collision.collides(collisionModel, data)) continue;
    }
    chain.update(ql);
    chain.jacobian(J);
    const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxLimbJoints> Jp = J.topRows<3>();
    const Mat3 A = Jp * Jp.transpose();
    for (int i = 0; i < chain.size(); ++i) db.q_.push_back(ql[i]);
    const Vec3 x = chain.X_WC().translation();
    db.pos_.insert(db.pos_.end(), {x.x(), x.y(), x.z()});
    const Quat r(chain.X_WC().linear());
    db.rot_.insert(db.rot_.end(), {r.x(), r.y(), r.z(), r.w()});
    db.manip_.push_back(std::sqrt(std::max(0.0, A.determinant())));
    db.jjt_.insert(db.jjt_.end(), {A(0, 0), A(0, 1), A(0, 2), A(1, 1), A(1, 2), A(2, 2)});
    if (progress && (db.manip_.size() & 255) == 0) progress->update(static_cast<double>(db.manip_.size()));
  }
  if (progress) progress->finish();
  // The post-processing of 10^6 samples takes about a second: polled between its steps too.
  auto poll = [&]() {
    if (p.stop()) throw Interrupted("samples " + limb.name + ": stopped after sampling");
  };
  poll();
  db.sortByVoxel();
  poll();
  db.index();
  return db;
}

void LimbSampleDatabase::sortByVoxel() {
  const int n = size();
  const octomap::OcTree tree(resolution_);
  std::vector<std::pair<std::uint64_t, int>> keyed(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec3 x = position(i);
    octomap::OcTreeKey k;
    if (!tree.coordToKeyChecked(x.x(), x.y(), x.z(), k))
      throw Error("limb '" + limbName_ + "': sample outside the octree's range");
    keyed[static_cast<std::size_t>(i)] = {mortonCode(k), i};
  }
  std::sort(keyed.begin(), keyed.end());
  auto permute = [&](std::vector<double>& v, std::size_t stride) {
    std::vector<double> out(v.size());
    for (int i = 0; i < n; ++i) {
      const auto from = static_cast<std::size_t>(keyed[static_cast<std::size_t>(i)].second) * stride;
      std::copy(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(from + stride),
                out.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(i) * stride));
    }
    v.swap(out);
  };
  permute(q_, static_cast<std::size_t>(nj_));
  permute(pos_, 3);
  permute(rot_, 4);
  permute(manip_, 1);
  permute(jjt_, 6);
}

const octomap::OcTree& LimbSampleDatabase::octree() const {
  static std::mutex fill;
  const std::lock_guard<std::mutex> lock(fill);
  if (!octreeFilled_) {
    for (int i = 0; i < size(); ++i) {
      const Vec3 x = position(i);
      // Lazy evaluation: no pruning, so every occupied voxel stays a depth-16 leaf. Every
      // position was checked to be inside the tree's range by index().
      octree_->updateNode(octree_->coordToKey(x.x(), x.y(), x.z()), true, true);
    }
    octree_->updateInnerOccupancy();
    octreeFilled_ = true;
  }
  return *octree_;
}

namespace {
using IndexNode = LimbSampleDatabase::IndexNode;

// The voxel table: the Morton code of each occupied voxel (the samples in voxel order) and
// where its samples start, followed by the sample count; the bounds of the positions.
void voxelTable(const LimbSampleDatabase& db, const octomap::OcTree& tree, const std::string& limbName,
                Eigen::AlignedBox3d& bounds, std::vector<std::uint64_t>& keys, std::vector<int>& starts) {
  const int n = db.size();
  for (int i = 0; i < n; ++i) {
    const Vec3 x = db.position(i);
    bounds.extend(x);
    octomap::OcTreeKey k;
    if (!tree.coordToKeyChecked(x.x(), x.y(), x.z(), k))
      throw Error("limb '" + limbName + "': sample outside the octree's range");
    const std::uint64_t m = mortonCode(k);
    if (!keys.empty() && m < keys.back()) throw Error("limb '" + limbName + "': samples are not stored in voxel order");
    if (keys.empty() || keys.back() != m) {
      keys.push_back(m);
      starts.push_back(i);
    }
  }
  starts.push_back(n);
}

// Float copies of the n positions, padded with `padding` zeros.
void floatCopies(const std::vector<double>& pos, int n, std::size_t padding, std::vector<float>& xs,
                 std::vector<float>& ys, std::vector<float>& zs) {
  const std::size_t padded = static_cast<std::size_t>(n) + padding;
  xs.assign(padded, 0.0f);
  ys.assign(padded, 0.0f);
  zs.assign(padded, 0.0f);
  for (int i = 0; i < n; ++i) {
    const double* x = &pos[3 * static_cast<std::size_t>(i)];
    xs[static_cast<std::size_t>(i)] = static_cast<float>(x[0]);
    ys[static_cast<std::size_t>(i)] = static_cast<float>(x[1]);
    zs[static_cast<std::size_t>(i)] = static_cast<float>(x[2]);
  }
}

// Level 0 of the linear octree: one node per voxel, bounding its samples exactly.
std::vector<IndexNode> voxelLevel(const std::vector<double>& pos, const std::vector<int>& starts, std::size_t voxels) {
  std::vector<IndexNode> level;
  level.reserve(voxels);
  for (std::size_t v = 0; v < voxels; ++v) {
    IndexNode node{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, starts[v], starts[v + 1], 0, 0};
    for (int i = node.first; i < node.last; ++i)
      for (int a = 0; a < 3; ++a) {
        const double x = pos[3 * static_cast<std::size_t>(i) + static_cast<std::size_t>(a)];
        node.lo[a] = std::min(node.lo[a], x);
        node.hi[a] = std::max(node.hi[a], x);
      }
    level.push_back(node);
  }
  return level;
}

// The level above `below` (whose node codes are `codes`): its nodes group those that share
// their code above it; their codes into parentCodes.
std::vector<IndexNode> parentLevel(const std::vector<IndexNode>& below, const std::vector<std::uint64_t>& codes,
                                   std::vector<std::uint64_t>& parentCodes) {
  std::vector<IndexNode> above;
  parentCodes.clear();
  for (std::size_t c = 0; c < below.size(); ++c) {
    const std::uint64_t code = codes[c] >> 3;
    const IndexNode& child = below[c];
    if (parentCodes.empty() || parentCodes.back() != code) {
      parentCodes.push_back(code);
      above.push_back({{child.lo[0], child.lo[1], child.lo[2]},
                       {child.hi[0], child.hi[1], child.hi[2]},
                       child.first,
                       child.last,
                       static_cast<int>(c),
                       static_cast<int>(c) + 1});
      continue;
    }
    IndexNode& node = above.back();
    for (int a = 0; a < 3; ++a) {
      node.lo[a] = std::min(node.lo[a], child.lo[a]);
      node.hi[a] = std::max(node.hi[a], child.hi[a]);
    }
    node.last = child.last;
    node.childEnd = static_cast<int>(c) + 1;
  }
  above.shrink_to_fit();
  return above;
}

// One level's boxes as floats, rounded outwards.
void floatBoxes(const std::vector<IndexNode>& nodes, LimbSampleDatabase::IndexBoxes& f) {
  const std::size_t count = nodes.size();
  for (int a = 0; a < 3; ++a) {
    f.c[a].assign(count + 8, 0.0f);
    f.h[a].assign(count + 8, -1.0f);  // padding: never overlaps anything
  }
  for (std::size_t i = 0; i < count; ++i)
    for (int a = 0; a < 3; ++a) {
      const IndexNode& node = nodes[i];
      const double c = 0.5 * (node.lo[a] + node.hi[a]);
      const float cf = static_cast<float>(c);
      // Half size rounded up, plus the centre's rounding error (and some): [cf - hf, cf + hf]
      // contains [lo, hi].
      const double need = std::max(node.hi[a] - static_cast<double>(cf), static_cast<double>(cf) - node.lo[a]);
      float hf = static_cast<float>(need);
      while (static_cast<double>(hf) < need) hf = std::nextafter(hf, HUGE_VALF);
      f.c[a][i] = cf;
      f.h[a][i] = hf;
    }
}
}  // namespace

void LimbSampleDatabase::index() {
  const int n = size();
  octree_ = std::make_unique<octomap::OcTree>(resolution_);
  bounds_.setEmpty();
  voxelKeys_.clear();
  voxelStart_.clear();
  voxelTable(*this, *octree_, limbName_, bounds_, voxelKeys_, voxelStart_);
  octreeFilled_ = false;
  voxelKeys_.shrink_to_fit();
  voxelStart_.shrink_to_fit();
  // Float copies of the positions, for candidate retrieval.
  floatCopies(pos_, n, kFloatPadding, xs_, ys_, zs_);
  // The linear octree: level 0 from the voxel table, then each level groups the nodes of the
  // level below that share their code above it.
  index_.clear();
  std::vector<std::uint64_t> codes(voxelKeys_), parentCodes;
  index_.push_back(voxelLevel(pos_, voxelStart_, voxelKeys_.size()));
  while (index_.back().size() > 1 && index_.size() < 17) {
    std::vector<IndexNode> above = parentLevel(index_.back(), codes, parentCodes);
    codes.swap(parentCodes);
    index_.push_back(std::move(above));
  }
  indexBoxes_.assign(index_.size(), IndexBoxes());
  for (std::size_t l = 0; l < index_.size(); ++l) floatBoxes(index_[l], indexBoxes_[l]);
}

int LimbSampleDatabase::voxelSamples(const octomap::OcTreeKey& k, int* begin) const {
  const std::uint64_t key = mortonCode(k);
  const auto it = std::lower_bound(voxelKeys_.begin(), voxelKeys_.end(), key);
  if (it == voxelKeys_.end() || *it != key) {
    *begin = 0;
    return 0;
  }
  const auto v = static_cast<std::size_t>(it - voxelKeys_.begin());
  *begin = voxelStart_[v];
  return voxelStart_[v + 1] - voxelStart_[v];
}

int LimbSampleDatabase::voxelFrom(std::uint64_t morton, int from) const {
  // Galloping search: traversals ask for increasing codes, usually a few voxels ahead.
  const int nv = voxelCount();
  int lo = std::max(0, from), step = 1, hi = lo;
  while (hi < nv && voxelKeys_[static_cast<std::size_t>(hi)] < morton) {
    lo = hi + 1;
    hi += step;
    step *= 2;
  }
  hi = std::min(hi, nv);
  return static_cast<int>(std::lower_bound(voxelKeys_.begin() + lo, voxelKeys_.begin() + hi, morton) -
                          voxelKeys_.begin());
}

void LimbSampleDatabase::joints(int i, LimbVector& out) const {
  out.resize(nj_);
  const double* q = joints(i);
  for (int j = 0; j < nj_; ++j) out[j] = q[j];
}

Vec3 LimbSampleDatabase::position(int i) const {
  const double* x = &pos_[3 * static_cast<std::size_t>(i)];
  return Vec3(x[0], x[1], x[2]);
}

Quat LimbSampleDatabase::orientation(int i) const {
  const double* r = &rot_[4 * static_cast<std::size_t>(i)];
  return Quat(r[3], r[0], r[1], r[2]);
}

Mat3 LimbSampleDatabase::jjt(int i) const {
  const double* a = &jjt_[6 * static_cast<std::size_t>(i)];
  Mat3 A;
  A << a[0], a[1], a[2], a[1], a[3], a[4], a[2], a[4], a[5];
  return A;
}

std::size_t LimbSampleDatabase::memoryBytes() const {
  std::size_t b = sizeof(*this);
  for (const auto* v : {&q_, &pos_, &rot_, &manip_, &jjt_}) b += v->capacity() * sizeof(double);
  b += voxelKeys_.capacity() * sizeof(std::uint64_t) + voxelStart_.capacity() * sizeof(int) + limbName_.capacity();
  b += (xs_.capacity() + ys_.capacity() + zs_.capacity()) * sizeof(float);
  for (const std::vector<IndexNode>& level : index_) b += level.capacity() * sizeof(IndexNode);
  for (const IndexBoxes& f : indexBoxes_)
    for (int a = 0; a < 3; ++a) b += (f.c[a].capacity() + f.h[a].capacity()) * sizeof(float);
  if (octree_ && octreeFilled_) b += octree_->memoryUsage();
  return b;
}

bool LimbSampleDatabase::operator==(const LimbSampleDatabase& o) const {
  auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * 8) == 0);
  };
  return limbName_ == o.limbName_ && limbIndex_ == o.limbIndex_ && key_ == o.key_ && seed_ == o.seed_ && nj_ == o.nj_ &&
         std::memcmp(&resolution_, &o.resolution_, 8) == 0 && attempts_ == o.attempts_ && same(q_, o.q_) &&
         same(pos_, o.pos_) && same(rot_, o.rot_) && same(manip_, o.manip_) && same(jjt_, o.jjt_) &&
         voxelKeys_ == o.voxelKeys_ && voxelStart_ == o.voxelStart_;
}

std::string LimbSampleDatabase::serialize() const {
  Writer payload;
  payload.pod(static_cast<std::uint32_t>(limbName_.size()));
  payload.out += limbName_;
  payload.pod(static_cast<std::int32_t>(limbIndex_));
  payload.pod(seed_);
  payload.pod(static_cast<std::int32_t>(nj_));
  payload.pod(resolution_);
  payload.pod(static_cast<std::int64_t>(attempts_));
  payload.pod(static_cast<std::int64_t>(size()));
  payload.doubles(q_);
  payload.doubles(pos_);
  payload.doubles(rot_);
  payload.doubles(manip_);
  payload.doubles(jjt_);
  Writer file;
  file.out.append(kMagic, sizeof kMagic);
  file.pod(kVersion);
  file.pod(static_cast<std::uint32_t>(0));
  file.pod(key_);
  file.pod(static_cast<std::uint64_t>(payload.out.size()));
  file.out += payload.out;
  file.pod(fnv1a(payload.out.data(), payload.out.size()));
  return file.out;
}

LimbSampleDatabase LimbSampleDatabase::deserialize(const std::string& bytes, std::uint64_t expectedKey,
                                                   const std::string& source, const TerminationCondition& stop) {
  auto poll = [&]() {
    if (stop()) throw Interrupted(source + ": stopped while loading the sample database");
  };
  Reader r{bytes, 0, bytes.size(), source};
  r.need(sizeof kMagic, "magic");
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw Error(source + ": not a sample database (bad magic)");
  r.pos = sizeof kMagic;
  const auto version = r.pod<std::uint32_t>("version");
  if (version != kVersion)
    throw Error(source + ": sample database format version " + std::to_string(version) + ", expected " +
                std::to_string(kVersion));
  r.pod<std::uint32_t>("reserved");
  const auto key = r.pod<std::uint64_t>("key");
  if (expectedKey != 0 && key != expectedKey)
    throw Error(source + ": stale sample database (key " + hex16(key) + ", expected " + hex16(expectedKey) + ")");
  const auto payloadSize = r.pod<std::uint64_t>("payload size");
  if (payloadSize > bytes.size() - r.pos || bytes.size() - r.pos - payloadSize != 8)
    throw Error(source + ": truncated sample database (payload of " + std::to_string(payloadSize) +
                " bytes, file has " + std::to_string(bytes.size()) + ")");
  const std::size_t start = r.pos;
  std::uint64_t checksum;
  std::memcpy(&checksum, bytes.data() + start + payloadSize, 8);
  if (checksum != fnv1a(bytes.data() + start, payloadSize))
    throw Error(source + ": corrupt sample database (checksum mismatch)");
  poll();
  r.end = start + payloadSize;
  LimbSampleDatabase db;
  db.key_ = key;
  const auto nameLen = r.pod<std::uint32_t>("limb name");
  r.need(nameLen, "limb name");
  db.limbName_.assign(bytes.data() + r.pos, nameLen);
  r.pos += nameLen;
  db.limbIndex_ = r.pod<std::int32_t>("limb index");
  db.seed_ = r.pod<std::uint64_t>("seed");
  db.nj_ = r.pod<std::int32_t>("joint count");
  db.resolution_ = r.pod<double>("resolution");
  db.attempts_ = static_cast<long>(r.pod<std::int64_t>("attempts"));
  const auto n = r.pod<std::int64_t>("sample count");
  if (db.nj_ < 1 || db.nj_ > kMaxLimbJoints || n < 0 || !(db.resolution_ > 0) || !std::isfinite(db.resolution_))
    throw Error(source + ": corrupt sample database (joint count, sample count or resolution out of range)");
  const auto N = static_cast<std::size_t>(n);
  r.doubles(db.q_, N * static_cast<std::size_t>(db.nj_), "joint values");
  r.doubles(db.pos_, 3 * N, "positions");
  r.doubles(db.rot_, 4 * N, "orientations");
  r.doubles(db.manip_, N, "manipulability");
  r.doubles(db.jjt_, 6 * N, "J J^T");
  if (r.pos != r.end) throw Error(source + ": corrupt sample database (trailing payload bytes)");
  poll();
  db.index();
  return db;
}

std::uint64_t sampleDatabaseKey(const RobotDescription& d, int limbIndex, const SampleDatabaseParameters& p) {
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  std::ostringstream os;
  os.precision(17);
  // Content, not names (robot and limb names are left out): robotContentHash covers the URDF,
  // SRDF and collision meshes.
  os << "acyclic-samples-v" << kVersion << "-content-check" << kSamplingCheckVersion << "\n"
     << robotContentHash(d) << '\n';
  os << d.model.joint(limb.rootJoint).name << ' ' << d.model.frame(limb.effectorFrame).name << ' '
     << limb.effectorOffset.transpose() << ' ' << limb.contactNormal.transpose() << ' '
     << contactTypeName(limb.contactType) << ' ' << limb.soleSize.transpose() << '\n';
  for (int j : limb.joints)
    os << d.model.joint(j).name << ' ' << d.model.joint(j).lower << ' ' << d.model.joint(j).upper << '\n';
  os << d.defaultConfiguration().transpose() << '\n';
  os << p.samples << ' ' << p.seed << ' ' << p.resolution << ' ' << p.selfCollision << '\n';
  const std::string s = os.str();
  const std::uint64_t h = fnv1a(s.data(), s.size());
  return h == 0 ? 1 : h;  // 0 means "any key" in deserialize
}

std::string defaultSampleCacheDir() {
  namespace fs = std::filesystem;
  if (const char* e = std::getenv("ACYCLIC_CACHE_DIR"); e && *e) return (fs::path(e) / "samples").string();
  if (const char* e = std::getenv("XDG_CACHE_HOME"); e && *e) return (fs::path(e) / "acyclic" / "samples").string();
  if (const char* e = std::getenv("HOME"); e && *e) return (fs::path(e) / ".cache" / "acyclic" / "samples").string();
  std::error_code ec;
  return (fs::temp_directory_path(ec) / "acyclic" / "samples").string();
}

std::string sampleDatabaseCachePath(const RobotDescription& d, int limbIndex, const SampleDatabaseParameters& p,
                                    const std::string& cacheDir) {
  namespace fs = std::filesystem;
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  const std::string dir = cacheDir.empty() ? defaultSampleCacheDir() : cacheDir;
  (void)limb;
  return (fs::path(dir) / (hex16(sampleDatabaseKey(d, limbIndex, p)) + ".samples")).string();
}

LimbSampleDatabase loadOrBuildSampleDatabase(const RobotDescription& d, int limbIndex,
                                             const SampleDatabaseParameters& p, const std::string& cacheDir,
                                             SampleCacheStatus* status) {
  namespace fs = std::filesystem;
  SampleCacheStatus local;
  SampleCacheStatus& st = status ? *status : local;
  st = SampleCacheStatus();
  st.path = sampleDatabaseCachePath(d, limbIndex, p, cacheDir);
  const std::uint64_t key = sampleDatabaseKey(d, limbIndex, p);
  if (fileExists(st.path)) {
    if (p.stop()) throw Interrupted("samples " + d.limbs[static_cast<std::size_t>(limbIndex)].name + ": stopped");
    try {
      LimbSampleDatabase db =
          LimbSampleDatabase::deserialize(readFile(st.path, limits::kMaxCacheFileBytes), key, st.path, p.stop);
      if (db.size() == p.samples &&
          db.jointCount() == static_cast<int>(d.limbs[static_cast<std::size_t>(limbIndex)].joints.size())) {
        // Keyed by content: a renamed or reordered limb reuses the file under its current name.
        db.limbName_ = d.limbs[static_cast<std::size_t>(limbIndex)].name;
        db.limbIndex_ = limbIndex;
        st.fromCache = true;
        ACYCLIC_DEBUG("samples " << d.limbs[static_cast<std::size_t>(limbIndex)].name << ": cache hit " << st.path);
        return db;
      }
      st.rebuildReason = st.path + ": sample database does not match the request (limb or sample count)";
    } catch (const Interrupted&) {
      throw;  // stopped: neither a stale file nor a reason to rebuild
    } catch (const Error& e) {
      st.rebuildReason = e.what();
    }
    ACYCLIC_WARN("rebuilding the limb sample database: " << st.rebuildReason);
  }
  LimbSampleDatabase db = LimbSampleDatabase::build(d, limbIndex, p);
  // Writing 10^6 samples takes a while too: a stopped run does not start it (and caches nothing).
  if (p.stop()) throw Interrupted("samples " + db.limbName() + ": stopped before caching");
  std::error_code ec;
  fs::create_directories(fs::path(st.path).parent_path(), ec);
  try {
    std::ostringstream meta;
    meta << "kind samples\nrobot " << d.name << "\nlimb " << db.limbName() << "\nurdf " << d.urdfPath << "\nsamples "
         << db.size() << "\nresolution " << p.resolution << "\n";
    writeFileAtomic(fs::path(st.path).replace_extension(".meta").string(), meta.str());
    writeFileAtomic(st.path, db.serialize());
  } catch (const Error& e) {
    ACYCLIC_WARN("cannot cache the sample database of limb " << db.limbName() << ": " << e.what());
  }
  return db;
}

}  // namespace acyclic
