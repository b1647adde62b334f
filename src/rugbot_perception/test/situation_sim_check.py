#!/usr/bin/env python3
"""rostest: the Situation in the Bullet simulator, one scenario per .test file (~scenario).

Everything waits on sim time with wall-clock deadlines; commands go out on a sim-time timer so the
simulator's 0.5 s deadman never fires while a scenario drives.
"""
import math
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rugbot_msgs.msg import SimEvent, Situation, SituationFlag, TrackCommand
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Trigger

F = SituationFlag
WALL_TIMEOUT = 60.0  # [s] of wall time for any one wait


def pitch_of(q):
    """REP 103 pitch [rad] of a quaternion: positive nose down."""
    return math.asin(max(-1.0, min(1.0, 2.0 * (q.w * q.y - q.z * q.x))))


class Scenario(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.situation = None
        self.truth = None
        self.events = []
        self.speed = 0.0
        self.subs = [
            rospy.Subscriber("situation", Situation, self._keep("situation")),
            rospy.Subscriber("sim/ground_truth", Odometry, self._keep("truth")),
            rospy.Subscriber("sim/events", SimEvent, lambda m: self.events.append(m)),
        ]
        self.cmd_pub = rospy.Publisher("track_cmd", TrackCommand, queue_size=1)
        self.wait_for(lambda: self.situation is not None and self.truth is not None, "a Situation and ground truth")
        # Commands sent before the simulator has connected would be lost.
        self.wait_for(lambda: self.cmd_pub.get_num_connections() > 0, "the simulator to subscribe to track_cmd")
        self.timer = rospy.Timer(rospy.Duration(0.05), self._command)

    def tearDown(self):
        self.timer.shutdown()
        for s in self.subs:
            s.unregister()

    def _keep(self, name):
        def cb(msg):
            with self.lock:
                setattr(self, name, msg)
        return cb

    def _command(self, _):
        cmd = TrackCommand()
        cmd.header.stamp = rospy.Time.now()
        cmd.left = cmd.right = self.speed
        self.cmd_pub.publish(cmd)

    def wait_for(self, condition, what, sim_timeout=None):
        """Waits until condition() holds; fails after WALL_TIMEOUT wall seconds or sim_timeout sim seconds."""
        deadline = time.time() + WALL_TIMEOUT
        sim_end = rospy.Time.now().to_sec() + sim_timeout if sim_timeout else None
        while not rospy.is_shutdown() and time.time() < deadline:
            with self.lock:
                if condition():
                    return
            if sim_end is not None and rospy.Time.now().to_sec() > sim_end:
                break
            time.sleep(0.01)
        self.fail("timed out waiting for " + what)

    def flag(self, f):
        return self.situation.flags[f]

    def test_scenario(self):
        getattr(self, "scenario_" + rospy.get_param("~scenario"))()

    # Facing a wall whose face is 0.45 m ahead of the front laser.
    def scenario_wall(self):
        rospy.wait_for_service("situation/calibrate_inclined_laser", 30.0)
        res = rospy.ServiceProxy("situation/calibrate_inclined_laser", Trigger)()
        self.assertTrue(res.success, res.message)
        path = res.message.split("saved to ")[-1]
        with open(path) as f:
            offsets = [float(line) for line in f if line.strip() and not line.startswith("#")]
        self.assertEqual(len(offsets), 682)
        # The URDF is the simulator's mount: what calibration finds is noise averaged over 20 scans.
        self.assertLess(max(abs(c) for c in offsets), 0.01)
        t0 = rospy.Time.now()
        self.wait_for(lambda: self.situation.header.stamp > t0, "a Situation after calibrating")
        with self.lock:
            obstacle, ditch = self.flag(F.OBSTACLE), self.flag(F.DITCH)
        self.assertTrue(obstacle.set)
        # Algorithm III.2: (d_max - d) / (d_max - d_min) = (0.60 - 0.45) / 0.32; the laser's 1 cm
        # noise makes the sector's shortest beam up to ~3 cm short.
        self.assertAlmostEqual(obstacle.directional[F.FRONT], 0.469, delta=0.12)
        # Sides (Algorithm III.1): the sector edges at 30 deg meet the wall at 0.45 / cos(30) = 0.52 m:
        # exp(-gamma (0.52 - 0.31)) = 0.61.
        for side in (F.LEFT, F.RIGHT):
            self.assertAlmostEqual(obstacle.directional[side], 0.61, delta=0.12)
        self.assertFalse(ditch.set, "flat floor read as a ditch")
        self.assertFalse(self.flag(F.STUCK).set)

    # Creeping at 0.15 m/s towards a ditch whose edge is at x = 0.6.
    def scenario_ditch(self):
        self.assertFalse(self.flag(F.DITCH).set, "a ditch seen from 1.2 m back")
        self.speed = 0.15
        self.wait_for(lambda: self.flag(F.DITCH).set, "Ditch", sim_timeout=15.0)
        self.speed = 0.0
        with self.lock:
            x = self.truth.pose.pose.position.x
            ditch, obstacle = self.flag(F.DITCH), self.flag(F.OBSTACLE)
        # The inclined beams meet the floor 0.33 m ahead of base_link: the edge is seen with
        # base_link near 0.27 m, the centre of mass 0.33 m before the edge.
        self.assertGreater(x, 0.15, "Ditch raised too early (x = %.2f)" % x)
        self.assertLess(x, 0.35, "Ditch raised too late (x = %.2f)" % x)
        self.assertGreaterEqual(ditch.directional[F.FRONT], 0.5)
        self.assertLess(obstacle.directional[F.FRONT], 0.5, "a fall is not an obstacle")
        stop = rospy.Time.now() + rospy.Duration(1.0)
        self.wait_for(lambda: rospy.Time.now() > stop, "a second of sim time standing")
        self.assertFalse([e for e in self.events if e.type in (SimEvent.FALL, SimEvent.TIP_OVER)],
                         "the robot fell")

    # Up the 15 deg ramp onto the 0.4 m deck.
    def scenario_ramp(self):
        self.speed = 0.3
        seen = {"climbing": 0, "worst_ditch": 0.0, "roll_pitch": 0, "worst_front": 0.0}

        def watch(msg):
            with self.lock:
                truth = self.truth
            if truth is None or pitch_of(truth.pose.pose.orientation) > -0.17:  # 10 deg nose up
                return
            seen["climbing"] += 1
            seen["worst_ditch"] = max(seen["worst_ditch"], msg.flags[F.DITCH].severity)
            seen["roll_pitch"] += msg.flags[F.ROLL_PITCH].set
            seen["worst_front"] = max(seen["worst_front"], msg.flags[F.OBSTACLE].directional[F.FRONT])

        sub = rospy.Subscriber("situation", Situation, watch)
        self.wait_for(lambda: self.truth.pose.pose.position.x > 2.4 and self.truth.pose.pose.position.z > 0.35,
                      "the robot on the deck", sim_timeout=25.0)
        self.speed = 0.0
        sub.unregister()
        self.assertGreater(seen["climbing"], 10, "never on the ramp")
        rospy.loginfo("ramp: %d Situations climbing; worst obstacle front %.2f, worst ditch %.2f",
                      seen["climbing"], seen["worst_front"], seen["worst_ditch"])
        # Eq. (1) with the pitch added to the tilt measures from the horizontal through the robot:
        # on the ramp the slope ahead reads as ~4 cm up, over the crest the deck as ~4 cm down.
        # Both are hazards of low severity (Remark 3.2's bands start at 3 and 4 cm), never a wall
        # or a drop that would stop the robot.
        self.assertLess(seen["worst_front"], 0.35, "the ramp read as a wall")  # measured 0.25
        self.assertLess(seen["worst_ditch"], 0.35, "the crest read as a drop")  # measured 0.20-0.23
        self.assertEqual(seen["roll_pitch"], 0, "15 deg is below the pitch warning (25 deg)")

    def scenario_ramp_passage(self):
        """Over the ramp passage's crest and down (worlds/test/ramp_passage.world, up 0.2 m at 15
        deg, a 0.6 m plateau, down to the foot at x = 1.05). Pitched down the ramp, the front
        laser's beams meet the floor beyond the foot: the ground filter clears those returns
        (scan_front_level, what the Situation and the autonomy read), and on level ground it
        clears none; the floor beyond the foot is no wall. And the crest is no ditch: level on the
        plateau the inclined laser's side beams pass over the open sides of the ramp's lower half to
        the room's floor 0.2 m below, which is beside the way, not in it."""
        self.speed = 0.3
        seen = {"descending": 0, "worst_front": 0.0, "cleared_descending": 0, "cleared_level": 0, "level": 0,
                "on_passage": 0, "ditch": [], "side_fall": 0.0}
        raw = {}  # stamp -> ranges of scan_front, for its scan_front_level twin

        def on_raw(msg):
            with self.lock:
                raw[msg.header.stamp] = msg.ranges
                for k in [k for k in raw if k < msg.header.stamp - rospy.Duration(1.0)]:
                    del raw[k]

        def on_level(msg):
            with self.lock:
                truth, before = self.truth, raw.get(msg.header.stamp)
            if truth is None or before is None:
                return
            cleared = sum(1 for a, b in zip(before, msg.ranges) if math.isfinite(a) and b == float("inf"))
            pitch = pitch_of(truth.pose.pose.orientation)
            if pitch > 0.17:  # 10 deg nose down
                seen["cleared_descending"] += cleared
            elif abs(pitch) < 0.03:
                seen["level"] += 1
                seen["cleared_level"] += cleared

        def watch(msg):
            with self.lock:
                truth = self.truth
            if truth is None:
                return
            x = truth.pose.pose.position.x
            if -1.05 < x < 1.05:
                seen["on_passage"] += 1
                d = msg.flags[F.DITCH].directional
                seen["side_fall"] = max(seen["side_fall"], d[F.LEFT], d[F.RIGHT])
                if msg.flags[F.DITCH].set:
                    seen["ditch"].append("x %.2f pitch %.0f deg severity %.2f" % (
                        x, math.degrees(pitch_of(truth.pose.pose.orientation)), msg.flags[F.DITCH].severity))
            if pitch_of(truth.pose.pose.orientation) > 0.17:
                seen["descending"] += 1
                seen["worst_front"] = max(seen["worst_front"], msg.flags[F.OBSTACLE].directional[F.FRONT])

        subs = [rospy.Subscriber("situation", Situation, watch), rospy.Subscriber("scan_front", LaserScan, on_raw),
                rospy.Subscriber("scan_front_level", LaserScan, on_level)]
        furthest = [-10.0]

        def past_the_foot():
            p = self.truth.pose.pose
            furthest[0] = max(furthest[0], p.position.x)
            return p.position.x > 1.2 and p.position.z < 0.02 and abs(pitch_of(p.orientation)) < 0.05

        try:
            self.wait_for(past_the_foot, "the robot past the ramp's foot", sim_timeout=40.0)
        except AssertionError as e:
            p = self.truth.pose.pose
            raise AssertionError("%s: furthest x %.2f, now at (%.2f, %.2f, %.2f) pitched %.0f deg" % (
                e, furthest[0], p.position.x, p.position.y, p.position.z, math.degrees(pitch_of(p.orientation))))
        self.speed = 0.0
        for sub in subs:
            sub.unregister()
        rospy.loginfo("ramp passage: %d Situations descending, worst obstacle front %.2f; ground returns cleared: %d "
                      "descending, %d in %d level scans; DITCH in %d of %d Situations on the passage %s, the worst side fall %.2f",
                      seen["descending"], seen["worst_front"], seen["cleared_descending"], seen["cleared_level"],
                      seen["level"], len(seen["ditch"]), seen["on_passage"], seen["ditch"][:10], seen["side_fall"])
        self.assertGreater(seen["descending"], 5, "never pitched down the ramp")
        self.assertGreater(seen["cleared_descending"], 100, "the floor beyond the foot was not cleared")
        self.assertGreater(seen["level"], 20)
        self.assertEqual(seen["cleared_level"], 0, "returns cleared on level ground")
        self.assertLess(seen["worst_front"], 0.35, "the floor beyond the ramp's foot read as a wall")
        self.assertGreater(seen["on_passage"], 50)
        self.assertEqual(seen["ditch"], [], "DITCH on the ramp passage")

    # Into the corner: walls 0.07 m ahead of the flippers and 0.4 m to the left of base_link.
    def scenario_corner(self):
        self.speed = 0.3
        t0 = rospy.Time.now().to_sec()
        self.wait_for(lambda: self.flag(F.MOTORS_STALLING).set, "MotorsStalling", sim_timeout=5.0)
        with self.lock:
            self.assertFalse(self.flag(F.STUCK).set, "Stuck before a window of samples")
            obstacle = self.flag(F.OBSTACLE)
            self.assertTrue(obstacle.set)
            # The flippers reach 0.35 m past the front laser and meet the wall first: the laser
            # stops ~0.35 m from it, (0.60 - 0.35) / 0.32 = 0.78. The left wall is 0.40 m from
            # the laser: exp(-gamma 0.09) = 0.81.
            self.assertGreater(obstacle.directional[F.FRONT], 0.7)
            self.assertGreater(obstacle.directional[F.LEFT], 0.7)
        self.wait_for(lambda: self.flag(F.STUCK).set, "Stuck", sim_timeout=12.0)
        stuck_after = rospy.Time.now().to_sec() - t0
        # N_w = 10 samples every 0.5 s span 4.5 s without motion.
        self.assertGreater(stuck_after, 4.5, "Stuck after %.1f s, before the window filled" % stuck_after)
        self.speed = 0.0
        self.wait_for(lambda: not self.flag(F.STUCK).set, "Stuck cleared once the robot stops trying",
                      sim_timeout=3.0)


if __name__ == "__main__":
    rospy.init_node("situation_sim_check")
    rostest.rosrun("rugbot_perception", "situation_sim", Scenario, sys.argv)
