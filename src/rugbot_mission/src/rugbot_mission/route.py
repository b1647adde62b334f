"""Driving a route of waypoints on a known pose (the simulator's ground truth): turn on the spot
towards each waypoint, then drive to it steering on the heading error. ROS-free: the caller
gives poses and sends the track speeds."""
import math


class RouteFollower:
    """Track speeds [m/s] that take a skid-steered robot through `waypoints` ([x, y] in order).

    It turns on the spot while the heading error is over `turn_first` [rad], so it stays on the
    straight lines between waypoints (in corridors and through doors), and slows down near each
    waypoint. A waypoint within `reach` [m] is reached."""

    def __init__(self, waypoints, track_width, speed=0.3, turn_rate=0.6, reach=0.15, turn_first=0.35):
        if track_width <= 0 or speed <= 0 or turn_rate <= 0 or reach <= 0:
            raise ValueError("RouteFollower: track_width, speed, turn_rate and reach must be > 0")
        self.waypoints = [(float(p[0]), float(p[1])) for p in waypoints]
        self.track_width, self.speed, self.turn_rate = track_width, speed, turn_rate
        self.reach, self.turn_first = reach, turn_first
        self.index = 0  # the waypoint driven to

    def done(self):
        return self.index >= len(self.waypoints)

    def command(self, x, y, yaw):
        """(left, right) track speeds from the pose (x, y, yaw); (0, 0) once the route is done.
        Passing a waypoint's reach moves on to the next one within the same call."""
        while not self.done():
            wx, wy = self.waypoints[self.index]
            dist = math.hypot(wx - x, wy - y)
            if dist >= self.reach:
                break
            self.index += 1
        if self.done():
            return 0.0, 0.0
        err = math.remainder(math.atan2(wy - y, wx - x) - yaw, 2 * math.pi)
        w = max(-self.turn_rate, min(self.turn_rate, 2.0 * err))
        v = 0.0 if abs(err) > self.turn_first else min(self.speed, 0.5 * dist + 0.05)
        return v - w * self.track_width / 2, v + w * self.track_width / 2
