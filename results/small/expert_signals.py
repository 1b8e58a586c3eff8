"""What a recording's labels say about red lights and braking: frames whose traffic_light is red,
how many of those the expert drives through at more than 5 km/h, and the share of frames braking
below the model driver's 0.4 threshold (results/small/README.md, points 3 and 4).
    python3 results/small/expert_signals.py RECORDING"""
import csv
import glob
import os
import sys


def expert_signals(recording):
    frames = red = red_moving = red_brake = low_brake = 0
    for log in sorted(glob.glob(os.path.join(recording, 'ep*', 'log.csv'))):
        with open(log, newline='') as f:
            for row in csv.DictReader(f):
                frames += 1
                brake = float(row['brake'])
                low_brake += brake < 0.4
                if row['traffic_light'] == '3':
                    red += 1
                    red_moving += float(row['speed_kmh']) > 5
                    red_brake += brake > 0.4
    return {'frames': frames, 'red_frames': red, 'red_frames_moving_over_5_kmh': red_moving,
            'red_frames_braking_over_0.4': red_brake, 'share_braking_below_0.4': low_brake / frames}


if __name__ == '__main__':
    print(expert_signals(sys.argv[1]))
