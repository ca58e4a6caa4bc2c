#!/usr/bin/env python3
"""A PLY cloud (classmate cloud) seen from above: each 2 cm cell takes the
colour of its highest point below 2.3 m (the ceiling left out).
Usage: /usr/bin/python3 scripts/cloud_top_view.py ROOM.ply OUT.png  (needs python3-open3d)"""
import numpy as np, open3d as o3d, sys
pc = o3d.io.read_point_cloud(sys.argv[1])
p = np.asarray(pc.points); c = np.asarray(pc.colors)
res=0.02; m = p[:,2] < 2.3
p=p[m]; c=c[m]
x0,y0 = p[:,0].min(), p[:,1].min()
W=int((p[:,0].max()-x0)/res)+1; H=int((p[:,1].max()-y0)/res)+1
img=np.ones((H,W,3))*0.2
ix=((p[:,0]-x0)/res).astype(int); iy=((p[:,1]-y0)/res).astype(int)
order=np.argsort(p[:,2])
img[H-1-iy[order], ix[order]] = c[order]
o3d.io.write_image(sys.argv[2], o3d.geometry.Image((img*255).astype(np.uint8)))
