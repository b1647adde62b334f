"""Coverage of the reachable area: the floor the robot's body can sweep from its start, rasterised
from the world's boxes, and the share of it a map has seen free."""
import math

import numpy as np
from scipy import ndimage

from rugbot_mission import world_geometry


def _covered(rects, gx, gy, resolution):
    """The cells (centres gx, gy) that rectangles [(cx, cy, yaw, half_x, half_y)] touch."""
    out = np.zeros(gx.shape, dtype=bool)
    for x0, y0, yaw, hx, hy in rects:
        c, s = math.cos(yaw), math.sin(yaw)
        lx, ly = c * (gx - x0) + s * (gy - y0), -s * (gx - x0) + c * (gy - y0)
        out |= (np.abs(lx) <= hx + resolution / 2) & (np.abs(ly) <= hy + resolution / 2)
    return out


class ReachableArea:
    """Cells (world frame, `resolution` [m]) of the floor that the robot's body can sweep: the
    free floor at laser height, eroded by `radius` (where the body's centre fits), flood-filled
    from `start`, and dilated back by `radius`. Voids behind gaps narrower than the body are not
    reachable, even where the lasers see into them. Where the world's ground plane lies more than
    `drop` [m] below the start's floor, the floor is its slabs (`world_geometry.floor_rectangles`)
    and a ditch or a drop between them counts as a wall: the body must keep off it."""

    def __init__(self, world_file, start, radius=0.33, resolution=0.05, height=0.40, drop=0.05):
        walls = world_geometry.rectangles(world_file, height)
        if not walls:
            raise ValueError("%s: no walls at %.2f m, nothing bounds the reachable area" % (world_file, height))
        # The walls' rotated corners bound the raster.
        corners = [(x0 + math.cos(yaw) * sx * hx - math.sin(yaw) * sy * hy, y0 + math.sin(yaw) * sx * hx + math.cos(yaw) * sy * hy)
                   for x0, y0, yaw, hx, hy in walls for sx in (-1, 1) for sy in (-1, 1)]
        xs, ys = [c[0] for c in corners], [c[1] for c in corners]
        self.resolution = resolution
        self.origin = (min(xs) - resolution, min(ys) - resolution)
        nx = int(math.ceil((max(xs) - self.origin[0]) / resolution)) + 2
        ny = int(math.ceil((max(ys) - self.origin[1]) / resolution)) + 2
        cx = self.origin[0] + (np.arange(nx) + 0.5) * resolution
        cy = self.origin[1] + (np.arange(ny) + 0.5) * resolution
        gx, gy = np.meshgrid(cx, cy)  # [row = y, column = x]
        occupied = _covered(walls, gx, gy, resolution)
        ground = world_geometry.ground_height(world_file)
        if ground is not None and ground < -drop:
            occupied |= ~_covered(world_geometry.floor_rectangles(world_file, lowest=-drop), gx, gy, resolution)
        clearance = ndimage.distance_transform_edt(~occupied) * resolution
        centre_fits = clearance > radius
        sc, sr = self.cell(start[0], start[1])
        if not (0 <= sr < ny and 0 <= sc < nx) or not centre_fits[sr, sc]:
            raise ValueError("the start (%.2f, %.2f) is not on free floor %.2f m from every wall" % (start[0], start[1], radius))
        labels, _ = ndimage.label(centre_fits)
        centres = labels == labels[sr, sc]
        reach = ndimage.distance_transform_edt(~centres) * resolution <= radius
        self.mask = reach & ~occupied
        self.cells = int(self.mask.sum())

    def cell(self, x, y):
        """(column, row) of the cell holding world point (x, y)."""
        return int(math.floor((x - self.origin[0]) / self.resolution)), int(math.floor((y - self.origin[1]) / self.resolution))

    def reaches(self, x, y, within=0.9):
        """Whether the robot's body can come within `within` [m] of world point (x, y): a victim
        there is one it can find (its cameras see it from that close). The arena generator and
        the scorecard both ask this, so a victim the generator calls reachable counts as such."""
        c, r = self.cell(x, y)
        k = int(math.ceil(within / self.resolution))
        r0, r1 = max(r - k, 0), min(r + k + 1, self.mask.shape[0])
        c0, c1 = max(c - k, 0), min(c + k + 1, self.mask.shape[1])
        if r0 >= r1 or c0 >= c1:
            return False
        rows, cols = np.nonzero(self.mask[r0:r1, c0:c1])
        if rows.size == 0:
            return False
        cx = self.origin[0] + (cols + c0 + 0.5) * self.resolution
        cy = self.origin[1] + (rows + r0 + 0.5) * self.resolution
        return bool((np.hypot(cx - x, cy - y) <= within).any())

    def area(self):
        """[m^2]"""
        return self.cells * self.resolution ** 2

    def covered(self, grid, to_world):
        """The share [0..1] of the reachable cells that `grid` (a MapGrid) marks free, the grid's
        cells placed in the world by `to_world(x, y) -> (wx, wy)` (arrays)."""
        return self.share(self.seen(grid, to_world))

    def share(self, seen):
        """The share [0..1] of the reachable cells that a mask of seen cells (seen()) covers."""
        return float((seen & self.mask).sum()) / max(self.cells, 1)

    def seen(self, grid, to_world):
        """This raster's cells that `grid` marks free (bool array; OR several for a team)."""
        seen = np.zeros(self.mask.shape, dtype=bool)
        rows, cols = np.nonzero(grid.free)
        if rows.size == 0:
            return seen
        mx = grid.origin[0] + (cols + 0.5) * grid.resolution
        my = grid.origin[1] + (rows + 0.5) * grid.resolution
        wx, wy = to_world(mx, my)
        c = np.floor((wx - self.origin[0]) / self.resolution).astype(int)
        r = np.floor((wy - self.origin[1]) / self.resolution).astype(int)
        inside = (r >= 0) & (r < self.mask.shape[0]) & (c >= 0) & (c < self.mask.shape[1])
        seen[r[inside], c[inside]] = True
        return seen


class MapGrid:
    """An occupancy grid's free cells: nav_msgs/OccupancyGrid without ROS (values 0..100, -1
    unknown; free below `free_below`)."""

    def __init__(self, data, width, height, resolution, origin, free_below=25):
        values = np.asarray(data, dtype=np.int16).reshape(height, width)
        self.free = (values >= 0) & (values < free_below)
        self.occupied = values >= 65
        self.resolution = resolution
        self.origin = origin  # (x, y) of cell (0, 0)'s corner, map frame, no rotation

    @classmethod
    def from_msg(cls, msg):
        o = msg.info.origin.position
        return cls(msg.data, msg.info.width, msg.info.height, msg.info.resolution, (o.x, o.y))
