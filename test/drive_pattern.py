#!/usr/bin/env python3
"""A scripted drive for scenarios: ~left and ~right track speeds [m/s] from sim time ~start for
~duration seconds [s], commanded at 20 Hz of sim time, then zero."""
import time

import rospy
from rugbot_msgs.msg import TrackCommand

if __name__ == "__main__":
    rospy.init_node("drive_pattern")
    left, right = rospy.get_param("~left", 0.25), rospy.get_param("~right", 0.35)
    start, duration = rospy.get_param("~start", 1.0), rospy.get_param("~duration", 10.0)
    pub = rospy.Publisher("track_cmd", TrackCommand, queue_size=1)
    # What is published before the driver connects is lost; wait for it (wall time: the clock
    # may not run yet).
    deadline = time.monotonic() + 60.0
    while pub.get_num_connections() == 0 and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.01)
    if pub.get_num_connections() == 0:
        rospy.logwarn("drive_pattern: nothing subscribes to track_cmd after 60 s; driving anyway")
    rate = rospy.Rate(20)
    while not rospy.is_shutdown():
        now = rospy.Time.now().to_sec()
        moving = start <= now < start + duration
        pub.publish(TrackCommand(left=left if moving else 0.0, right=right if moving else 0.0))
        if now >= start + duration + 1.0:
            break
        rate.sleep()
