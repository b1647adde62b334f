#!/usr/bin/env python3
"""rostest: one lap of a world driven on ground truth (~waypoints out, then back) while the SLAM
maps it. The SLAM's pose stays within ~max_pose_error of ground truth all the way, and the
map's occupied cells lie within ~max_wall_error of the world's walls (their ~wall_quantile).

The map frame is the robot's pose at the SLAM's first scan; it is tied to the world by the first SLAM pose and the
ground truth at its stamp. Waits are on sim time with wall-clock deadlines."""
import bisect
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from rugbot_msgs.msg import TrackCommand

from rugbot_mission import world_geometry
from rugbot_mission.route import RouteFollower

LASER_HEIGHT = 0.40  # [m] urdf laser_front


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2])


class Lap(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth_t, self.truth = [], []
        self.slam = []  # (stamp, x, y, yaw) in the map frame
        self.map = None
        self.subs = [
            rospy.Subscriber("sim/ground_truth", Odometry, self._on_truth, queue_size=100),
            rospy.Subscriber("slam/pose", PoseStamped, self._on_slam, queue_size=100),
            rospy.Subscriber("map", OccupancyGrid, self._on_map, queue_size=1),
        ]
        self.cmd_pub = rospy.Publisher("track_cmd", TrackCommand, queue_size=1)
        self.wait_for(lambda: self.truth and self.slam, "ground truth and a SLAM pose", 60.0)
        self.wait_for(lambda: self.cmd_pub.get_num_connections() > 0, "the simulator to subscribe to track_cmd", 60.0)

    def tearDown(self):
        for s in self.subs:
            s.unregister()

    def _on_truth(self, m):
        p = m.pose.pose
        with self.lock:
            self.truth_t.append(m.header.stamp.to_sec())
            self.truth.append((p.position.x, p.position.y, yaw_of(p.orientation)))

    def _on_slam(self, m):
        p = m.pose
        with self.lock:
            self.slam.append((m.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)))

    def _on_map(self, m):
        with self.lock:
            self.map = m

    def wait_for(self, condition, what, wall_timeout):
        deadline = time.monotonic() + wall_timeout
        while not condition():
            self.assertFalse(rospy.is_shutdown(), "shut down waiting for " + what)
            self.assertLess(time.monotonic(), deadline, "no %s within %.0f s" % (what, wall_timeout))
            time.sleep(0.02)

    def truth_at(self, t):
        with self.lock:
            i = bisect.bisect_left(self.truth_t, t)
            i = min([j for j in (i - 1, i) if 0 <= j < len(self.truth_t)], key=lambda j: abs(self.truth_t[j] - t))
            return self.truth_t[i], self.truth[i]

    def drive(self, waypoints, track_width):
        """Turn to each waypoint on the spot, then drive to it steering on ground truth."""
        follower = RouteFollower(waypoints, track_width)
        rate = rospy.Rate(20)
        index, deadline = -1, 0.0
        while not follower.done():
            with self.lock:
                x, y, th = self.truth[-1]
            if follower.index != index:
                index, deadline = follower.index, time.monotonic() + 90.0
            self.assertLess(time.monotonic(), deadline, "stuck at (%.2f, %.2f, %.2f) on the way to (%.1f, %.1f)"
                            % ((x, y, th) + tuple(follower.waypoints[index])))
            left, right = follower.command(x, y, th)
            self.cmd_pub.publish(TrackCommand(left=left, right=right))
            rate.sleep()
        for _ in range(10):
            self.cmd_pub.publish(TrackCommand(left=0.0, right=0.0))
            rospy.sleep(0.05)

    def test_lap(self):
        waypoints = rospy.get_param("~waypoints")
        rects = world_geometry.rectangles(rospy.get_param("~world"), LASER_HEIGHT)
        self.assertGreater(len(rects), 5, "walls in the world file")
        with self.lock:
            t0, x0, y0, th0 = self.slam[0]
        _, truth0 = self.truth_at(t0)
        world_from_map = compose(truth0, inverse((x0, y0, th0)))
        start = self.truth[-1][:2]
        self.drive(waypoints + list(reversed(waypoints[:-1])) + [start], rospy.get_param("/track_width", 0.42))
        lap_end = rospy.Time.now()
        self.wait_for(lambda: self.map is not None and self.map.header.stamp > lap_end, "a map after the lap", 30.0)

        # The pose against ground truth, at every SLAM pose of the lap.
        with self.lock:
            poses = list(self.slam)
        worst, errors = (0.0, 0.0), []
        for t, x, y, th in poses:
            tt, truth = self.truth_at(t)
            if abs(tt - t) > 0.05:
                continue
            est = compose(world_from_map, (x, y, th))
            e = math.hypot(est[0] - truth[0], est[1] - truth[1])
            errors.append(e)
            worst = max(worst, (e, t - t0))
        self.assertGreater(len(errors), 100, "SLAM poses with ground truth")

        # The map's occupied cells against the walls.
        m = self.map
        res, ox, oy = m.info.resolution, m.info.origin.position.x, m.info.origin.position.y
        dists = []
        for k, v in enumerate(m.data):
            if v < 65:
                continue
            i, j = k % m.info.width, k // m.info.width
            wx, wy, _ = compose(world_from_map, (ox + (i + 0.5) * res, oy + (j + 0.5) * res, 0.0))
            dists.append(world_geometry.distance(rects, wx, wy))
        dists.sort()
        self.assertGreater(len(dists), 400, "occupied cells: the walls were mapped")
        q = rospy.get_param("~wall_quantile", 0.95)
        at_q = dists[int(q * (len(dists) - 1))]
        mean_pose = sum(errors) / len(errors)
        rospy.loginfo("slam lap: %d poses, error mean %.3f m, max %.3f m at %.0f s; %d occupied cells, "
                      "distance to walls mean %.3f m, %.0f %% within %.3f m, max %.3f m",
                      len(errors), mean_pose, worst[0], worst[1], len(dists), sum(dists) / len(dists),
                      100 * q, at_q, dists[-1])
        print("slam lap: pose error mean %.3f m, max %.3f m; walls: %.0f %% of %d occupied cells within %.3f m"
              % (mean_pose, worst[0], 100 * q, len(dists), at_q))
        self.assertLess(worst[0], rospy.get_param("~max_pose_error", 0.10),
                        "pose %.3f m off ground truth %.0f s into the lap" % worst)
        self.assertLess(at_q, rospy.get_param("~max_wall_error", 0.05), "the map's walls against the world's")


if __name__ == "__main__":
    rospy.init_node("slam_sim_lap_check")
    rostest.rosrun("rugbot_mapping", "slam_sim_lap", Lap, sys.argv)
