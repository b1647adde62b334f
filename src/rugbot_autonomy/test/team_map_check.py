#!/usr/bin/env python3
"""rostest: the team map joins two robots' maps through tf in the world frame. robot1's map is 2 x
1 m of free cells, unknown for x >= 1.5; robot2's is 1 x 0.5 m of walls in a frame 2 m east and
turned 90 deg, so it covers world x in [1.5, 2], y in [0, 1]: the team map is robot1's free
cells and robot2's walls where robot1 knows nothing."""
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid


def grid(frame, width, height, cell):
    g = OccupancyGrid()
    g.header.frame_id = frame
    g.info.resolution = 0.1
    g.info.width, g.info.height = width, height
    g.info.origin.orientation.w = 1.0
    g.data = [cell(i, j) for j in range(height) for i in range(width)]
    return g


class TeamMap(unittest.TestCase):
    def test_two_maps_become_one_in_the_world(self):
        latest = []
        rospy.Subscriber("/team/map", OccupancyGrid, latest.append)
        pubs = [rospy.Publisher("/robot%d/map" % k, OccupancyGrid, queue_size=1, latch=True) for k in (1, 2)]
        pubs[0].publish(grid("robot1/map", 20, 10, lambda i, j: -1 if i >= 15 else 0))
        pubs[1].publish(grid("robot2/map", 10, 5, lambda i, j: 100))
        end = time.time() + 30
        while time.time() < end and not (latest and sum(c == 100 for c in latest[-1].data) > 0):
            time.sleep(0.05)
        self.assertTrue(latest, "no team/map")
        m = latest[-1]
        self.assertEqual(m.header.frame_id, "world")
        self.assertEqual((m.info.width, m.info.height), (20, 10))
        self.assertAlmostEqual(m.info.origin.position.x, 0.0, places=6)
        self.assertAlmostEqual(m.info.origin.position.y, 0.0, places=6)
        cell = lambda x, y: m.data[int(y / 0.1) * m.info.width + int(x / 0.1)]
        self.assertEqual(cell(0.55, 0.55), 0, "robot1's free cell")
        self.assertEqual(cell(1.75, 0.55), 100, "robot2's wall where robot1 knows nothing")
        self.assertEqual(cell(1.75, 0.05), 100)
        self.assertEqual(sum(c == 100 for c in m.data), 5 * 10)
        self.assertEqual(sum(c == -1 for c in m.data), 0)


if __name__ == "__main__":
    rospy.init_node("team_map_check")
    rostest.rosrun("rugbot_autonomy", "team_map_check", TeamMap)
