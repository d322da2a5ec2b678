# Two natural finger motions that are not among the built-in sequences, for
# `chromocap evaluate --poses` (docs/RESULTS.md, "Where the residual is"). Writes wave.poses and
# grip.poses (pose_file.h format, finger angles only) into the current directory; deterministic.
import math, random
names = []
for f in ["thumb","index","middle","ring","little"]:
    js = ["cmc_flex","cmc_abd","mcp_flex","ip_flex"] if f=="thumb" else ["mcp_flex","mcp_abd","pip_flex","dip_flex"]
    names += [f+"_"+j for j in js]
def smooth(x): x=max(0.0,min(1.0,x)); return x*x*(3-2*x)
def write(path, rows):
    with open(path,"w") as o:
        o.write("chromocap-poses 1\nfps 30\ncolumns "+" ".join(names)+"\n")
        for r in rows: o.write(" ".join("%.2f"%v for v in r)+"\n")
N=150
# 1. wave: each finger curls and opens in turn (counting on the fingers), thumb last.
rows=[]
for i in range(N):
    t=i/30.0; r=[]
    for f in range(5):
        c=0.5-0.5*math.cos(2*math.pi*(t/2.5 - 0.12*f))
        if f==0: r += [35*c, 15+10*c, 45*c, 30*c]
        else: r += [80*c, (4-f)*2*(1-c), 95*c, 60*c]
    rows.append(r)
write("wave.poses", rows)
# 2. grip: random key shapes per finger, smoothly blended (grasp, hook, claw, bent-flat, straight).
random.seed(7)
shapes=[(0,0,0,0),(75,0,90,55),(25,0,85,60),(85,0,0,0),(40,0,45,30),(-10,0,85,65),(88,0,100,65)]
thumbs=[(0,0,0,0),(12,20,50,30),(42,20,0,-5),(50,25,35,30),(-15,0,0,0),(10,12,25,20)]
keys=[[random.choice(thumbs)]+[random.choice(shapes) for _ in range(4)] for _ in range(8)]
rows=[]
for i in range(N):
    u=i/N*(len(keys)-1); k=int(u); a=smooth((u-k)*1.6-0.3); k2=min(k+1,len(keys)-1)
    r=[]
    for f in range(5):
        for j in range(4): r.append((1-a)*keys[k][f][j]+a*keys[k2][f][j])
    rows.append(r)
write("grip.poses", rows)
