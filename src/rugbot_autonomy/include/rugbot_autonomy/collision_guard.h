// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <deque>
#include <utility>
#include <vector>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/pose2d.h"
#include "rugbot_autonomy/track_drive.h"
#include "rugbot_perception/steep_obstacles.h"

namespace rugbot_autonomy {

struct CollisionGuardParams {
  double min_x = -0.30, max_x = 0.56;  ///< [m] the body's box in base_link (flippers included)
  double min_y = -0.32, max_y = 0.32;
  double margin = 0.03;      ///< [m] grown by this
  double horizon = 0.6;      ///< [s] a command is checked this far ahead
  double step = 0.1;         ///< [s] in steps of this
  double memory = 60.0;      ///< [s] scans are remembered at most this long (the laser cannot see beside and behind)
  double memory_distance = 3.0;  ///< [m] and until the laser has travelled this far since: drift grows with travel, not time
  double drift = 0.08;       ///< [m per m travelled since a point was seen] grown onto its margin: odometry's drift
  double max_range = 1.5;    ///< [m] farther returns cannot be reached within the horizon
  double relearn_distance = 0.3;  ///< [m] after forget(), only forward until the laser has driven this far ahead
  double relearn_radius = 1.0;    ///< [m] and on arcs no tighter than this: the tail swings out little
  double relearn_speed = 0.1;     ///< [m/s] the creep forward that relearns when nothing else may move
  double teammate_margin = 0.15;  ///< [m] another robot's box is grown by this: it moves too
  double victim_radius = 0.4;     ///< [m] a found victim is kept off as a disc this wide (0: not)
  /// [m] a depth point the latest scan's beam meets within this of it is the laser's (a wall): only
  /// what the beam passes over is kept, so the narrow camera's long memory holds no walls.
  double laser_overlap = 0.15;
  /// [s] a newer depth view drops older depth points where it looks only once they are this old:
  /// the steepness of a lying victim's round head flickers from frame to frame near the camera,
  /// and each frame that missed it had cleared the last one's points (a mission's robot crept
  /// onto victim 3's head between the frames that stopped it)
  double depth_hold = 1.0;
  /// [m] a remembered point is superseded by a newer scan only where that scan's beam at its
  /// bearing is valid and reaches at least this close to it (the same wall seen again, or nothing
  /// there any more). A beam that ends farther in front hides the point, and an invalid beam (NaN,
  /// an error code) says nothing: the point is kept. Within this the newer return replaces it.
  double view_tolerance = 0.05;
  void validate() const;
};

/**
 * @brief Where a depth camera was when it took a cloud, and what it can see: the frustum within
 * which a newer cloud has the say over older obstacle points.
 */
struct DepthView {
  Pose2D pose;                    ///< the camera in odom (its heading)
  double z = 0.0;                 ///< [m] its height above the ground plane
  double pitch = 0.0;             ///< [rad] down positive (REP 103)
  double horizontal_fov = 0.829;  ///< [rad] SwissRanger SR-3000
  double vertical_fov = 0.691;    ///< [rad]
  double min_range = 0.3;         ///< [m] nearer, the camera measures nothing
  /** @brief Whether a point (x, y in odom, z above the ground) lies where this view measures, within `max_range`. */
  bool sees(const rugbot_perception::Point3& p, double max_range) const;
};

/**
 * A safety layer under every behaviour. The front laser sees 240 degrees ahead, but a long robot
 * turning near a wall swings its rear corners into space the laser last saw seconds ago. The
 * guard remembers recent scan points in the odometry frame and checks a command by moving the
 * body's box along its arc for `horizon`; a command that would touch a point is replaced by the
 * nearest safe one of a few: less turn, then less speed. The memory is in the odometry frame,
 * which drifts as the belts slip, so a point's margin grows with the travel since it was seen
 * (`drift`). The front laser, 0.4 m up, does not see what lies lower (a victim not yet found, a
 * low box); a depth camera's steep obstacle points are remembered beside the scans, each source
 * superseding only its own older points, where it looks now. A point already within the margin of a
 * side shrinks that side's margin to its gap, so the robot may keep its distance from a wall it is
 * scraping past (driving along it, or away) but not close it; only points inside the body itself
 * are ignored (noise, or a touch that only moving away resolves). Where a new scan looks, older
 * points are dropped: the newer view counts, so odometry slip cannot leave phantoms in view, and
 * what is remembered is mostly the blind side.
 */
class CollisionGuard {
 public:
  explicit CollisionGuard(const CollisionGuardParams& params = {}, const TrackGeometry& geometry = {});

  /** @brief Remembers a scan taken at `time` [s] with the laser at `laser_in_odom`. */
  void addScan(const rugbot_perception::LaserScan& scan, const Pose2D& laser_in_odom, double time);
  /**
   * @brief Remembers a depth camera's obstacle points (x, y in odom, z above the ground) taken at
   * `time` [s] from `view`; depth points within its view taken `depth_hold` or more before are
   * dropped, scan points are not.
   * Points the latest scan sees (its beam ends within `laser_overlap` of them) are left to it.
   */
  void addObstacles(const std::vector<rugbot_perception::Point3>& points, const DepthView& view, double time);
  /**
   * @brief Whether `cmd` keeps the body clear of every remembered point, from `pose` (odom).
   * `trail` (optional): the way the robot came; while relearning, a motion that keeps the body
   * inside the footprints it had along it is safe too, whatever its direction: it was there.
   */
  bool safe(const TrackCommand& cmd, const Pose2D& pose, const Trail* trail = nullptr) const;
  /**
   * @brief `cmd`, or the nearest safe alternative; `blocked` (optional) is set when no alternative
   * that moves is safe (the result then stands still).
   */
  TrackCommand guard(const TrackCommand& cmd, const Pose2D& pose, bool* blocked = nullptr,
                     const Trail* trail = nullptr) const;
  /**
   * @brief The other robots now (odom frame), a box of this robot's size each. They are kept off
   * like remembered points, grown by `teammate_margin`, and replaced at every call: a teammate
   * moves, and behind the robot (Back Off's trail) no laser sees it come.
   */
  void setTeammates(const std::vector<Pose2D>& poses_in_odom);
  /**
   * @brief The found victims now (x, y in odom), each kept off as a disc of `victim_radius`: a
   * victim lies below the front laser, and wherever the depth camera does not look (behind, while
   * Back Off reverses) nothing else shows it. Replaced at every call, as the map corrects them.
   */
  void setVictims(const std::vector<rugbot_perception::Point3>& positions_in_odom);
  /**
   * @brief The map's walls near the robot now (x, y in odom). The guard's own memory ends with
   * travel (`memory_distance`) or a forget(), and Back Off reverses and turns into exactly that
   * blind side; the SLAM map still holds what the lasers saw there. Kept off like remembered
   * points, with no drift margin (the map is corrected for drift). Where the latest scan looks, it
   * has the say, as over older scans: the map lags and its cells are coarse. Replaced at every call.
   */
  void setMapWalls(const std::vector<rugbot_perception::Point3>& walls_in_odom);
  /**
   * @brief [m] From `pose` (odom) to the nearest thing the guard keeps the body off (remembered
   * points, map walls, teammates' and victims' outlines); infinity where none is within `max_range`.
   */
  double clearance(const Pose2D& pose) const;
  /** @brief Remembered scan and depth points (teammates, victims and map walls not counted). */
  std::size_t points() const;
  /**
   * @brief Everything the guard keeps the body off now, in odom, for a viewer: remembered scan
   * points and map walls (z 0.4, the laser's plane), depth points (their z), teammates' and
   * victims' outlines (z 0).
   */
  std::vector<rugbot_perception::Point3> obstacles() const;
  /** @brief The remembered depth points alone (odom): what lies below the laser, off the map. */
  std::vector<rugbot_perception::Point3> depthObstacles() const;
  /**
   * @brief Forgets every remembered scan (after slip the memory may hold the world shifted; the
   * map's walls stay, the map is corrected for slip). Until
   * the laser has driven `relearn_distance` forward, only forward arcs count as safe: reversing or
   * turning on the spot would swing the body into space nothing vouches for, and the forgotten
   * wall may well be real. Except where not even the creep forward is clear (a wall right ahead):
   * nothing could relearn, so the map's walls and what the laser sees now judge every motion.
   */
  void forget();
  /** @brief Whether the guard forgot its memory and has not driven far enough forward since. */
  bool relearning() const { return forward_ < relearn_until_; }
  /**
   * @brief While relearning: straight forward at `relearn_speed` if that is clear, so a robot whose
   * behaviour only reverses or turns (Back Off) is not held for good. The caller decides whether
   * forward is wise (not towards a ditch). False, and zero, when not relearning or not clear.
   */
  bool relearnCreep(const Pose2D& pose, TrackCommand* cmd) const;

 private:
  /** @brief The box checked along an arc: the body grown by each side's margin. */
  struct Box {
    double min_x, max_x, min_y, max_y;
  };
  /** @brief A remembered point in base_link, and how much farther than `box` it must stay, along and across. */
  struct Near {
    double x, y, extra_x, extra_y;
  };
  /**
   * @brief Remembered points within reach of the body at `speed` [m/s], in base_link, outside the
   * body now; `box` gets the body grown by the margin, each side shrunk to the gap of the points
   * already within its margin. A point's extras are its drift, each at most its gap outside `box`
   * now along its axis.
   */
  std::vector<Near> nearby(const Pose2D& pose, double speed, Box* box) const;
  /** @brief Whether the arc (v [m/s], w [rad/s]) is clear, and allowed while relearning. */
  bool clear(const std::vector<Near>& pts, const Box& box, double v, double w, const Pose2D& pose,
             const Trail* trail) const;
  /** @brief Whether the arc (v [m/s], w [rad/s]) keeps `box`, grown by each point's extras, off them. */
  bool clearOf(const std::vector<Near>& pts, const Box& box, double v, double w) const;
  /** @brief Whether the body along the arc stays within its footprints at the trail's poses. */
  bool withinTrail(const Trail& trail, const Pose2D& pose, double v, double w) const;

  struct Memory {
    double time;
    double odometer;           ///< [m] the laser's travel when the scan was taken
    bool depth = false;        ///< a depth camera's points (with z), not a scan's
    std::vector<double> x, y;  ///< odom frame
    std::vector<double> z;     ///< [m] above the ground; depth points only
    /** @brief Drops the points k for which `drop(k)` holds, keeping the rest in order. */
    template <class Drop>
    void dropWhere(Drop drop) {
      std::size_t kept = 0;
      for (std::size_t k = 0; k < x.size(); ++k) {
        if (drop(k)) continue;
        x[kept] = x[k];
        y[kept] = y[k];
        if (depth) z[kept] = z[k];
        ++kept;
      }
      x.resize(kept);
      y.resize(kept);
      if (depth) z.resize(kept);
    }
  };
  /**
   * @brief Whether the latest scan vouches for (x, y) in odom: within its field of view and
   * `max_range`, its beam there valid and reaching at least to within `view_tolerance` of it.
   */
  bool inLatestView(double x, double y) const;
  /** @brief Drops the map's walls the latest scan vouches for. */
  void dropWallsInView();
  /** @brief Drops memories too old or too far travelled. */
  void expire(double time);
  double odometer_ = 0.0;      ///< [m] the laser's travel so far
  double forward_ = 0.0;       ///< [m] the laser's travel so far along its heading, forward only
  double relearn_until_ = 0.0; ///< [m] forward_ at which relearning ends
  bool have_laser_ = false;
  Pose2D last_laser_;
  rugbot_perception::LaserScan last_scan_;
  CollisionGuardParams params_;
  TrackGeometry geometry_;
  std::deque<Memory> scans_;
  Memory walls_{};  ///< the map's walls the latest scan does not see, odom frame
  std::vector<double> mate_x_, mate_y_;  ///< the teammates' outlines, odom frame
  std::vector<double> victim_x_, victim_y_;  ///< the found victims' discs' outlines, odom frame
};

}  // namespace rugbot_autonomy
