"""Writes pile_in_box_grains.csv: 200 free grains on a lattice above a floor of 50 fixed grains.

Run with Debian's python3 from this folder; the output is committed, so this is only needed to
change the scene. Seeded, so it reproduces the file byte for byte.
"""

import random

SPACING = 0.026  # [m]
random.seed(7)
rows = []
grain_id = 0
for j in range(5):
    for i in range(10):
        rows.append((grain_id, (i + 0.5) * SPACING, (j + 0.5) * SPACING, 0.011, 0, 0, 0, 0.011, 1))
        grain_id += 1
for k in range(4):
    for j in range(5):
        for i in range(10):
            v = [0.1 * random.uniform(-1, 1) for _ in range(3)]
            r = random.uniform(0.01, 0.0125)
            rows.append((grain_id, (i + 0.5) * SPACING, (j + 0.5) * SPACING, (k + 1.5) * SPACING,
                         *v, r, 0))
            grain_id += 1

with open("pile_in_box_grains.csv", "w") as f:
    f.write("id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,radius_m,"
            "density_kg_m3,fixed\n")
    for row in rows:
        gid, x, y, z, vx, vy, vz, r, fixed = row
        f.write(f"{gid},{x:.6f},{y:.6f},{z:.6f},{vx:.6f},{vy:.6f},{vz:.6f},0,0,0,{r:.6f},3200,"
                f"{fixed}\n")
