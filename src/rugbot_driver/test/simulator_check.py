#!/usr/bin/env python3
"""rostest: the simulator publishes every topic at its stated rate in sim time, and tf is complete."""
import sys
import unittest

import rospy
import rostest
import tf2_ros
from rospy.msg import AnyMsg

# topic: (rate [Hz] in sim time, relative tolerance)
EXPECTED = {
    "scan_front": 10.0, "scan_down": 10.0, "imu/data": 100.0, "odom": 50.0, "joint_states": 50.0,
    "motor_status": 20.0, "swissranger/points": 5.0, "stereo/points": 5.0, "camera/image_raw": 5.0,
    "thermal/image_raw": 5.0, "co2": 2.0, "sim/ground_truth": 50.0, "sim/victims": 50.0,
}
FRAMES = ["laser_front", "laser_down", "imu_link", "camera_link", "thermal_link", "swissranger_link",
          "stereo_link", "co2_link", "flipper_left_link", "flipper_right_link"]


class SimulatorTopics(unittest.TestCase):
    def test_rates_and_tf(self):
        window = rospy.get_param("~window", 3.0)  # [s] of sim time
        stamps = {t: [] for t in EXPECTED}
        subs = [rospy.Subscriber(t, AnyMsg, lambda m, t=t: stamps[t].append(rospy.Time.now().to_sec()))
                for t in EXPECTED]
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        # Wait (on wall time: sim time may not run yet) for the clock and every topic.
        deadline = rospy.get_rostime()
        import time
        wall_deadline = time.time() + 120.0
        while not rospy.is_shutdown() and time.time() < wall_deadline and rospy.Time.now().to_sec() < 2.0:
            time.sleep(0.05)
        start = rospy.Time.now().to_sec()
        self.assertGreater(start, 0.0, "no /clock from the simulator")
        for t in stamps:
            stamps[t].clear()
        while not rospy.is_shutdown() and time.time() < wall_deadline and rospy.Time.now().to_sec() < start + window:
            time.sleep(0.02)
        elapsed = rospy.Time.now().to_sec() - start
        self.assertGreater(elapsed, 0.9 * window, "sim time stopped")
        for s in subs:
            s.unregister()
        for topic, rate in EXPECTED.items():
            measured = len(stamps[topic]) / elapsed
            self.assertAlmostEqual(measured, rate, delta=0.15 * rate + 1.0 / elapsed,
                                   msg="%s: %.2f Hz in sim time, expected %.1f" % (topic, measured, rate))
        for frame in FRAMES + ["base_link"]:
            source = "odom" if frame == "base_link" else "base_link"
            ok = buf.can_transform(source, frame, rospy.Time(0), rospy.Duration(5.0))
            self.assertTrue(ok, "no tf %s -> %s" % (source, frame))


if __name__ == "__main__":
    rospy.init_node("simulator_check")
    rostest.rosrun("rugbot_driver", "simulator_topics", SimulatorTopics, sys.argv)
