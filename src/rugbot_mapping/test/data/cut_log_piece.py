#!/usr/bin/env python3
"""Cuts a piece out of a laser log for the log tests: the scans, odometry and /tf between two
times (seconds from the log's first scan), /tf_static whole, and the relations whose two stamps
both lie in the piece.

usage: cut_log_piece.py BAG RELATIONS FIRST LAST OUT   (writes OUT.bag, lz4, and OUT.relations)
"""
import sys

import rosbag


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    bag_path, relations_path, first, last, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
    with rosbag.Bag(bag_path) as bag:
        t0 = next(bag.read_messages(topics=['/scan']))[1].header.stamp.to_sec()
        lo, hi = t0 + first, t0 + last
        with rosbag.Bag(out + '.bag', 'w', compression=rosbag.Compression.LZ4) as piece:
            for topic, msg, t in bag.read_messages():
                stamp = msg.transforms[0].header.stamp.to_sec() if topic in ('/tf', '/tf_static') else msg.header.stamp.to_sec()
                # odometry a second either side, so that every scan of the piece lies between two samples
                margin = 1.0 if topic == '/odom' else 0.0
                if topic == '/tf_static' or lo - margin <= stamp <= hi + margin:
                    piece.write(topic, msg, t)
    kept = 0
    with open(relations_path) as src, open(out + '.relations', 'w') as dst:
        for line in src:
            f = line.split()
            if len(f) >= 8 and not f[0].startswith('#') and lo <= float(f[0]) <= hi and lo <= float(f[1]) <= hi:
                dst.write(line)
                kept += 1
    print('cut_log_piece: %s.bag (%.0f s) and %d relations' % (out, last - first, kept))


if __name__ == '__main__':
    main()
