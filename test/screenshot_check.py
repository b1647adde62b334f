"""The check on a mission's final rviz picture, shared by the mission rostests."""
import os

import numpy as np
import rospy


def check_screenshot(test, path, min_free=0.10):
    """A mission's final rviz picture (top-down: rviz/mission.rviz, or two_robots.rviz for a team)
    shows the map and a victim with its number: the map's grey free cells (at least `min_free` of
    the picture) and black walls (at least 0.01), a confirmed victim's yellow sphere, and its white
    label beside it."""
    from PIL import Image
    test.assertTrue(os.path.exists(path), "no final screenshot at " + path)
    img = np.asarray(Image.open(path).convert("RGB")).astype(int)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    grey = (abs(r - g) < 8) & (abs(g - b) < 8)
    free = grey & (r > 150) & (r < 215)
    wall = grey & (r < 35)
    yellow = (r > 200) & (g > 160) & (b < 100) & (r - b > 120)
    white = (r > 225) & (g > 225) & (b > 180)  # the label, blended a little with the sphere
    rospy.loginfo("screenshot: free %.3f, walls %.3f, yellow %d px, white %d px", free.mean(), wall.mean(),
                  yellow.sum(), white.sum())
    test.assertGreater(free.mean(), min_free, "the map's free cells")
    test.assertGreater(wall.mean(), 0.01, "the map's walls")
    test.assertGreater(yellow.sum(), 40, "a confirmed victim's sphere")
    # A label: white pixels within 25 px of yellow ones.
    ys, xs = np.nonzero(yellow)
    near = 0
    for y, x in zip(ys[::10], xs[::10]):
        near += white[max(0, y - 25):y + 25, max(0, x - 25):x + 25].sum()
    test.assertGreater(near, 0, "a victim's number beside its sphere")

