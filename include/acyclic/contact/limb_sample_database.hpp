#pragma once
/// @file
/// The limb sample database of the paper's Section V-C: per limb, N valid limb configurations
/// (default 10^4) generated offline — uniform within the joint limits, the rest of the robot in
/// its reference posture, rejected when the limb's geometry collides with the rest of the
/// robot — with their effector placement in the limb-root frame L and precomputed heuristic
/// inputs (Appendix B), indexed in an OctoMap octree by effector position.
///
/// Samples are stored in voxel order (sorted by the Morton code of their voxel, ties by draw
/// order), so each voxel's samples are contiguous and a traversal meets them by increasing index.
/// Per sample i (all in L): the limb joint values, the contact point p_i (Limb::effectorOffset in
/// the effector frame) and the contact frame orientation (limb_kinematics.hpp), the
/// manipulability sqrt(det(J J^T)) of the 3 x n POSITION Jacobian J of the contact point with
/// respect to the limb's joints (eq. 15), and J J^T itself (3 x 3 symmetric) for EFORT (eq. 14).
///
/// The octree (octomap::OcTree, resolution a parameter) marks every voxel holding at least one
/// sample as occupied; a sorted voxel table maps each occupied leaf to its samples, and the
/// occupied nodes are also kept as a linear octree with the exact bounds of their samples
/// (indexLevel). Candidate retrieval (candidate_retrieval.hpp) traverses it, never all samples.
///
/// Cache files: binary, `<dir>/<key>.samples` (+ `<key>.meta`, robot and limb names for
/// `acyclic cache list`), written atomically; see
/// docs/contact-generation.md for the layout. Stale (key mismatch) and corrupt (bad magic,
/// version, size or checksum, truncated) files are detected and rebuilt with a warning.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/termination.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace octomap {  // <octomap/OcTree.h>: only the database and its tests read the octree
class OcTree;
class OcTreeKey;
}  // namespace octomap

namespace acyclic {

class SamplingHullCache;  // acyclic/reachability/limb_self_collision.hpp

struct SampleDatabaseParameters {
  long samples = 10000;         ///< N valid configurations (the paper's 10^4)
  std::uint64_t seed = 0;       ///< seeds the core Rng drawing them
  double resolution = 0.03;     ///< octree voxel size (m)
  bool selfCollision = true;    ///< reject samples where the limb hits the rest of the robot
  long maxAttemptsFactor = 50;  ///< give up after maxAttemptsFactor * samples draws
  bool progress = true;         ///< core/progress.hpp stage "samples LIMB"
  /// Polled while sampling; when it fires build() throws Interrupted (nothing is cached). Not
  /// part of the key.
  TerminationCondition stop;
  /// Hulls shared with the other limbs' builds (reachability/limb_self_collision.hpp; used when
  /// it belongs to the description built, null: computed by the build). Not part of the key.
  std::shared_ptr<const SamplingHullCache> hulls;
};

struct SampleCacheStatus;

/// Immutable after build/load; shared read-only by every thread.
class LimbSampleDatabase {
 public:
  LimbSampleDatabase();
  ~LimbSampleDatabase();
  LimbSampleDatabase(LimbSampleDatabase&&) noexcept;
  LimbSampleDatabase& operator=(LimbSampleDatabase&&) noexcept;

  /// Samples limb `limb` (index in description.limbs).
  /// @throws InputError naming `samples` / `resolution` for samples <= 0 or resolution <= 0 or
  /// not finite; Error when too few collision-free configurations are found.
  static LimbSampleDatabase build(const RobotDescription& description, int limb,
                                  const SampleDatabaseParameters& parameters);

  /// The binary cache representation (deterministic: equal databases give equal bytes).
  std::string serialize() const;
  /// Parses serialize()'s output. @throws Error naming `source` and what is wrong (magic,
  /// version, key mismatch when expectedKey != 0, truncated, checksum, inconsistent sizes);
  /// Interrupted when `stop` fires (polled between the checksum, the parse and the index: a
  /// 10^6-sample file takes about half a second).
  static LimbSampleDatabase deserialize(const std::string& bytes, std::uint64_t expectedKey = 0,
                                        const std::string& source = "<bytes>", const TerminationCondition& stop = {});

  const std::string& limbName() const { return limbName_; }
  int limbIndex() const { return limbIndex_; }
  std::uint64_t key() const { return key_; }
  int size() const { return static_cast<int>(manip_.size()); }
  int jointCount() const { return nj_; }
  double resolution() const { return resolution_; }
  long attempts() const { return attempts_; }  ///< configurations drawn to get size() valid ones

  /// Limb joint values of sample i (jointCount() values, limb order).
  const double* joints(int i) const { return &q_[static_cast<std::size_t>(i) * nj_]; }
  void joints(int i, LimbVector& out) const;
  /// Contact point of sample i in L.
  Vec3 position(int i) const;
  /// Contact frame orientation of sample i in L.
  Quat orientation(int i) const;
  /// sqrt(det(J J^T)) of the 3 x n position Jacobian (eq. 15).
  double manipulability(int i) const { return manip_[static_cast<std::size_t>(i)]; }
  /// J J^T of the position Jacobian, in L.
  Mat3 jjt(int i) const;

  /// The octree of effector positions (occupied leaf = at least one sample inside). Filled on
  /// the first call (the planner reads the linear index and the voxel table, not this tree).
  const octomap::OcTree& octree() const;
  /// Number of occupied leaves (voxels).
  int voxelCount() const { return static_cast<int>(voxelKeys_.size()); }
  /// Samples of the voxel with OctoMap key k (depth 16): samples are stored in voxel order
  /// (sorted by mortonCode of their voxel, then by draw order), so a voxel's samples are the
  /// indices [*begin, *begin + n); n = 0 when the voxel is unoccupied.
  int voxelSamples(const octomap::OcTreeKey& k, int* begin) const;
  /// Index of the first occupied voxel whose Morton code is >= morton, searching from voxel
  /// `from` on (voxelCount() if none).
  int voxelFrom(std::uint64_t morton, int from) const;
  /// Morton code of occupied voxel v and its samples [voxelStart(v), voxelStart(v + 1)).
  std::uint64_t voxelCode(int v) const { return voxelKeys_[static_cast<std::size_t>(v)]; }
  int voxelStart(int v) const { return voxelStart_[static_cast<std::size_t>(v)]; }
  /// Axis-aligned bounds of the sample positions in L.
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }

  /// Contact points of all samples, x y z per sample (3 size() doubles, L).
  const double* positions() const { return pos_.data(); }
  /// The same points as float coordinate arrays (structure of arrays, L), each followed by
  /// kFloatPadding zeros so that vectorised loops may read a whole lane group past any sample.
  static constexpr int kFloatPadding = 16;
  const float* xs() const { return xs_.data(); }
  const float* ys() const { return ys_.data(); }
  const float* zs() const { return zs_.data(); }

  /// The occupied nodes of the octree as a linear octree with exact bounds: level 0 holds the
  /// occupied voxels, level k the occupied nodes k levels above the leaves (2^k x 2^k x 2^k
  /// voxels), each level in Morton order, up to the first level with a single node. A node holds
  /// the samples [first, last) (contiguous: samples are in voxel order), lo/hi bound their
  /// contact points exactly (L; usually much smaller than the node's cube), and its children
  /// are the nodes [childBegin, childEnd) of the level below (none on level 0). Derived from the
  /// positions at build and load, like the octree, for candidate retrieval.
  struct IndexNode {
    double lo[3], hi[3];
    int first, last, childBegin, childEnd;
  };
  int indexLevels() const { return static_cast<int>(index_.size()); }
  const std::vector<IndexNode>& indexLevel(int level) const { return index_[static_cast<std::size_t>(level)]; }
  /// The boxes of one level's nodes as float centres and half sizes (structure of arrays, each
  /// followed by 8 padding entries of empty boxes), rounded outwards: each float box contains
  /// its node's exact box. For the vectorised node tests of candidate retrieval.
  struct IndexBoxes {
    std::vector<float> c[3], h[3];
  };
  const IndexBoxes& indexBoxes(int level) const { return indexBoxes_[static_cast<std::size_t>(level)]; }

  /// Bytes held (sample arrays, voxel table, octree nodes): the figure of the 5 MB budget.
  std::size_t memoryBytes() const;

  /// Bitwise equality of every stored array and field.
  bool operator==(const LimbSampleDatabase& other) const;

 private:
  friend LimbSampleDatabase loadOrBuildSampleDatabase(const RobotDescription&, int, const SampleDatabaseParameters&,
                                                      const std::string&, SampleCacheStatus*);
  void sortByVoxel();  // reorders the samples by voxel (build only)
  void index();        // voxel table and linear octree from the positions

  std::string limbName_;
  int limbIndex_ = -1;
  std::uint64_t key_ = 0, seed_ = 0;
  int nj_ = 0;
  double resolution_ = 0.03;
  long attempts_ = 0;
  std::vector<double> q_, pos_, rot_, manip_, jjt_;  // N*nj, 3N, 4N (x y z w), N, 6N (xx xy xz yy yz zz)
  std::unique_ptr<octomap::OcTree> octree_;          // its key arithmetic; the nodes when octreeFilled_
  mutable bool octreeFilled_ = false;
  std::vector<std::uint64_t> voxelKeys_;       // Morton codes of the occupied voxels, increasing
  std::vector<int> voxelStart_;                // size voxels + 1
  std::vector<float> xs_, ys_, zs_;            // positions as floats, N + kFloatPadding each
  std::vector<std::vector<IndexNode>> index_;  // linear octree, level 0 = voxels
  std::vector<IndexBoxes> indexBoxes_;         // index_'s boxes as floats
  Eigen::AlignedBox3d bounds_;
};

/// Morton code of a depth-16 OctoMap key: the octree's child indices (x | y << 1 | z << 2)
/// from the root down, 3 bits per level; increasing codes = depth-first traversal order.
std::uint64_t mortonCode(const octomap::OcTreeKey& key);

/// 64-bit FNV-1a of everything the samples depend on, by content and not by name:
/// robotContentHash (URDF, SRDF, collision meshes), the limb definition (root joint, effector
/// frame and offset, contact normal and type, sole size, joint limits; not the limb's name),
/// the reference posture, N, seed, resolution, self-collision flag and the file format version.
std::uint64_t sampleDatabaseKey(const RobotDescription& description, int limb,
                                const SampleDatabaseParameters& parameters);

/// Default cache folder: $ACYCLIC_CACHE_DIR/samples, else $XDG_CACHE_HOME/acyclic/samples, else
/// $HOME/.cache/acyclic/samples, else the system temporary folder + acyclic/samples.
std::string defaultSampleCacheDir();

/// The cache file of a limb's database in `cacheDir`.
std::string sampleDatabaseCachePath(const RobotDescription& description, int limb,
                                    const SampleDatabaseParameters& parameters, const std::string& cacheDir);

/// How loadOrBuildSampleDatabase got its database.
struct SampleCacheStatus {
  bool fromCache = false;
  std::string path;
  std::string rebuildReason;  ///< why a present cache file was not used (empty when absent or used)
};

/// The cached database when the file is present and valid; otherwise built and written to the
/// cache atomically (a failure to write is a warning, the built database is returned).
/// @param cacheDir empty: defaultSampleCacheDir().
LimbSampleDatabase loadOrBuildSampleDatabase(const RobotDescription& description, int limb,
                                             const SampleDatabaseParameters& parameters,
                                             const std::string& cacheDir = "", SampleCacheStatus* status = nullptr);

}  // namespace acyclic
