#!/usr/bin/env python3
"""rostest node: runs the off-screen screenshot tool against the running graph and checks the
picture (or, with ~expect_failure, that the tool fails with the expected message).

Parameters: ~config (rviz file), ~wait_for (comma list), ~timeout [s], ~hue ("LO:HI" degrees
that must cover ~min_fraction of the centre), ~expect_failure (substring of the error),
~start_after (sim time [s] to wait for first, e.g. while the robot maps), ~output_dir, ~name."""
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "scripts")


class ScreenshotCheck(unittest.TestCase):
    def test_screenshot(self):
        config = rospy.get_param("~config")
        expect_failure = rospy.get_param("~expect_failure", "")
        out_dir = rospy.get_param("~output_dir", "") or tempfile.mkdtemp(prefix="screenshot_")
        os.makedirs(out_dir, exist_ok=True)
        png = os.path.join(out_dir, rospy.get_param("~name", "screenshot") + ".png")
        start_after = rospy.get_param("~start_after", 0.0)
        deadline = time.time() + 120.0
        while start_after > 0 and rospy.Time.now().to_sec() < start_after and time.time() < deadline:
            time.sleep(0.1)
        cmd = [sys.executable, os.path.join(TOOLS, "rviz_screenshot"), "--config", config,
               "--output", png, "--wait-for", rospy.get_param("~wait_for", ""),
               "--timeout", str(rospy.get_param("~timeout", 60.0))]
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
        report = f"exit {run.returncode}\nstdout: {run.stdout}\nstderr: {run.stderr}"
        if expect_failure:
            self.assertNotEqual(run.returncode, 0, report)
            self.assertIn(expect_failure, run.stderr, report)
            self.assertFalse(os.path.exists(png), "a failed screenshot left a file")
            return
        self.assertEqual(run.returncode, 0, report)
        check = [sys.executable, os.path.join(TOOLS, "png_check"), png]
        hue = rospy.get_param("~hue", "")
        if hue:
            check += ["--hue", hue, "--min-fraction", str(rospy.get_param("~min_fraction", 0.01))]
        result = subprocess.run(check, capture_output=True, text=True)
        rospy.loginfo(result.stdout.strip())
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)


if __name__ == "__main__":
    rospy.init_node("screenshot_check")
    rostest.rosrun("rugbot_operator", "screenshot_check", ScreenshotCheck)
