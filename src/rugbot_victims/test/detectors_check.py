#!/usr/bin/env python3
"""rostest: bad thermal and camera images (wrong encoding, sizes that do not add up, empty) are
refused with a message; the detector goes on and turns the next good image into a detection
located from the depth cloud."""
import math
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from rosgraph_msgs.msg import Log
from rugbot_msgs.msg import VictimDetection
from sensor_msgs import point_cloud2
from sensor_msgs.msg import Image
from std_msgs.msg import Header


def thermal(width=160, height=120):
    t = np.full((height, width), 20.0, dtype=np.float32)
    t[50:70, 40:70] = 36.5  # a person left of the centre
    return Image(header=Header(frame_id="thermal_link"), width=width, height=height, encoding="32FC1",
                 step=width * 4, data=t.tobytes())


class Detectors(unittest.TestCase):
    def test_bad_images_then_a_good_one(self):
        lock = threading.Lock()
        detections, refusals = [], []
        subs = [rospy.Subscriber("victim_detections", VictimDetection, lambda m: detections.append(m)),
                rospy.Subscriber("/rosout", Log, lambda m: refusals.append(m.msg) if "refused" in m.msg else None)]
        tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "thermal_link", "swissranger_link"
        t.transform.rotation.w = 1.0
        tf.sendTransform(t)
        thermal_pub = rospy.Publisher("thermal/image_raw", Image, queue_size=10)
        camera_pub = rospy.Publisher("camera/image_raw", Image, queue_size=10)
        cloud_pub = rospy.Publisher("swissranger/points", point_cloud2.PointCloud2, queue_size=1)
        deadline = time.time() + 20
        while time.time() < deadline and (thermal_pub.get_num_connections() == 0 or cloud_pub.get_num_connections() == 0
                                          or camera_pub.get_num_connections() == 0):
            time.sleep(0.05)
        bad_encoding = thermal()
        bad_encoding.encoding = "rgb8"
        short = thermal()
        short.data = short.data[:1000]
        empty = Image(header=Header(frame_id="thermal_link"), encoding="32FC1")
        for m in (bad_encoding, short, empty):
            thermal_pub.publish(m)
        camera_pub.publish(Image(header=Header(frame_id="camera_link"), width=10, height=10, encoding="bgr8", step=30,
                                 data=bytes(20)))
        # A wall of depth points 1.5 m ahead across the camera's view, then the good image.
        ys, zs = np.meshgrid(np.linspace(-1.0, 1.0, 81), np.linspace(-0.7, 0.7, 57))
        points = [(1.5, float(y), float(z)) for y, z in zip(ys.ravel(), zs.ravel())]
        deadline = time.time() + 20
        while time.time() < deadline and not detections:
            stamp = rospy.Time.now()
            cloud_pub.publish(point_cloud2.create_cloud_xyz32(Header(frame_id="swissranger_link", stamp=stamp), points))
            good = thermal()
            good.header.stamp = stamp
            thermal_pub.publish(good)
            time.sleep(0.2)
        for s in subs:
            s.unregister()
        self.assertTrue(detections, "the good image after the bad ones gave no detection")
        d = detections[0]
        self.assertEqual(d.source, VictimDetection.THERMAL)
        self.assertTrue(d.has_position)
        # The wall 1.5 m ahead, then 0.2 m (~centre_beyond) on along the ray.
        r = math.sqrt(d.position.x ** 2 + d.position.y ** 2 + d.position.z ** 2)
        self.assertAlmostEqual(d.position.x * (r - 0.2) / r, 1.5, delta=0.01)
        self.assertGreater(d.position.y, 0.0)  # left of the centre is +y
        self.assertAlmostEqual(d.temperature, 36.5, delta=0.1)
        self.assertEqual(d.image.encoding, "32FC1")
        self.assertTrue(any("thermal_detector" in r for r in refusals), refusals)
        self.assertTrue(any("motion_detector" in r for r in refusals), refusals)


if __name__ == "__main__":
    rospy.init_node("detectors_check")
    rostest.rosrun("rugbot_victims", "detectors", Detectors, sys.argv)
