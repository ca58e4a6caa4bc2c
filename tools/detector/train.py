#!/usr/bin/python3
"""Trains Classmate's detector on frames written by `classmate dataset detection`.

    /usr/bin/python3 tools/detector/train.py --train DIR --val DIR --out MODEL.onnx

(scripts/train_detector.sh runs the whole recipe: data, training, export.)
Runs on the CPU (torch from Debian's python3-torch). Writes the ONNX model,
its class names beside it (MODEL.names) and the training figures
(MODEL.json: epochs, minutes, loss, validation mAP@0.5 per class).
"""
import argparse
import json
import math
import os
import random
import sys
import time

import numpy as np
import torch
import torch.nn.functional as F
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from model import STRIDES, Detector, cell_centres, decode, export_onnx  # noqa: E402
from metrics import mean_ap, nms  # noqa: E402


def load_split(folder):
    names = [n.strip() for n in open(os.path.join(folder, "classes.names")) if n.strip()]
    stems = sorted(f[:-4] for f in os.listdir(os.path.join(folder, "images")) if f.endswith(".png"))
    images, labels = [], []
    for s in stems:
        images.append(np.asarray(Image.open(os.path.join(folder, "images", s + ".png")).convert("RGB")))
        rows = []
        path = os.path.join(folder, "labels", s + ".txt")
        for line in open(path) if os.path.exists(path) else []:
            c, cx, cy, w, h = line.split()
            rows.append([int(c), float(cx), float(cy), float(w), float(h)])
        labels.append(np.array(rows, dtype=np.float32).reshape(-1, 5))
    return names, np.stack(images), labels


def to_pixels(label, width, height):
    """[class, x0, y0, x1, y1] in pixels from YOLO's normalised rows."""
    out = np.zeros((len(label), 5), np.float32)
    out[:, 0] = label[:, 0]
    out[:, 1] = (label[:, 1] - label[:, 3] / 2) * width
    out[:, 2] = (label[:, 2] - label[:, 4] / 2) * height
    out[:, 3] = (label[:, 1] + label[:, 3] / 2) * width
    out[:, 4] = (label[:, 2] + label[:, 4] / 2) * height
    return out


def augment(img, boxes, rng):
    """Flip, scale and shift, colour, blur and noise: lighting and sensors vary."""
    h, w, _ = img.shape
    x = torch.from_numpy(img).permute(2, 0, 1).float() / 255.0
    b = boxes.copy()
    if rng.random() < 0.5:
        x = x.flip(2)
        b[:, [1, 3]] = w - b[:, [3, 1]]
    if rng.random() < 0.5:  # zoom in or out about a random point
        s = rng.uniform(0.75, 1.3)
        nh, nw = int(round(h * s)), int(round(w * s))
        y = F.interpolate(x[None], size=(nh, nw), mode="bilinear", align_corners=False)[0]
        canvas = torch.full((3, h, w), 0.5)
        ox = rng.randint(min(0, w - nw), max(0, w - nw))
        oy = rng.randint(min(0, h - nh), max(0, h - nh))
        sx0, sy0 = max(0, -ox), max(0, -oy)
        dx0, dy0 = max(0, ox), max(0, oy)
        cw, ch = min(w - dx0, nw - sx0), min(h - dy0, nh - sy0)
        canvas[:, dy0:dy0 + ch, dx0:dx0 + cw] = y[:, sy0:sy0 + ch, sx0:sx0 + cw]
        x = canvas
        b[:, 1:] *= s
        b[:, [1, 3]] += ox
        b[:, [2, 4]] += oy
        area0 = (b[:, 3] - b[:, 1]) * (b[:, 4] - b[:, 2])
        b[:, [1, 3]] = b[:, [1, 3]].clip(0, w)
        b[:, [2, 4]] = b[:, [2, 4]].clip(0, h)
        area1 = (b[:, 3] - b[:, 1]) * (b[:, 4] - b[:, 2])
        keep = (area1 > 0.35 * np.maximum(area0, 1e-6)) & (b[:, 3] - b[:, 1] >= 3) & (b[:, 4] - b[:, 2] >= 3)
        b = b[keep]
    # colour: brightness, contrast, per-channel gain (white balance), gamma
    x = x * rng.uniform(0.6, 1.4) + rng.uniform(-0.1, 0.1)
    x = (x - x.mean()) * rng.uniform(0.7, 1.3) + x.mean()
    x = x * torch.tensor([rng.uniform(0.85, 1.15) for _ in range(3)]).view(3, 1, 1)
    x = x.clamp(0, 1) ** rng.uniform(0.7, 1.4)
    if rng.random() < 0.3:
        k = torch.tensor([1.0, 2.0, 1.0])
        k = (k[:, None] * k[None, :]) / 16.0
        x = F.conv2d(x[:, None], k[None, None], padding=1)[:, 0]
    x = x + torch.randn_like(x) * rng.uniform(0.0, 0.04)
    return x.clamp(0, 1), b


def assign(boxes, centres, strides, nc, radius=2.5):
    """Targets per cell (FCOS-style centre sampling with a size range per level).

    A cell is positive for a box when it lies inside the box, within `radius`
    strides of the box's centre, and the box's longer side fits the cell's
    level; a cell claimed by several boxes goes to the smallest. Returns the
    class targets [N, nc] and, per positive cell, its box [N, 4] (x0 y0 x1 y1)
    and a mask."""
    n = centres.shape[0]
    cls_t = torch.zeros(n, nc)
    box_t = torch.zeros(n, 4)
    pos = torch.zeros(n, dtype=torch.bool)
    if len(boxes) == 0:
        return cls_t, box_t, pos
    g = torch.from_numpy(boxes)
    gb = g[:, 1:]
    gc = 0.5 * (gb[:, :2] + gb[:, 2:])
    side = (gb[:, 2:] - gb[:, :2]).max(1).values
    area = (gb[:, 2] - gb[:, 0]) * (gb[:, 3] - gb[:, 1])
    c = centres[:, None, :]
    inside = (c[..., 0] > gb[:, 0]) & (c[..., 0] < gb[:, 2]) & (c[..., 1] > gb[:, 1]) & (c[..., 1] < gb[:, 3])
    s = strides[:, None]
    near = ((c - gc[None]).abs() <= radius * s[..., None]).all(-1)
    lo = torch.where(strides == STRIDES[0], 0.0, 48.0)[:, None]
    hi = torch.where(strides == STRIDES[0], 96.0, 1e9)[:, None]
    fits = (side[None] >= lo) & (side[None] <= hi)
    # tiny boxes: their centre cell is always positive on the finest level
    cell = ((c - gc[None]).abs() <= 0.5 * s[..., None]).all(-1) & (strides[:, None] == STRIDES[0])
    ok = ((inside & near) | cell) & fits
    cost = torch.where(ok, area[None].expand(n, -1), torch.full((n, len(g)), float("inf")))
    best, idx = cost.min(1)
    pos = torch.isfinite(best)
    box_t[pos] = gb[idx[pos]]
    cls_t[pos, g[idx[pos], 0].long()] = 1.0
    return cls_t, box_t, pos


def giou(a, b):
    lt = torch.max(a[:, :2], b[:, :2])
    rb = torch.min(a[:, 2:], b[:, 2:])
    inter = (rb - lt).clamp(min=0).prod(1)
    aa = (a[:, 2:] - a[:, :2]).clamp(min=0).prod(1)
    ab = (b[:, 2:] - b[:, :2]).clamp(min=0).prod(1)
    union = aa + ab - inter + 1e-7
    iou = inter / union
    elt = torch.min(a[:, :2], b[:, :2])
    erb = torch.max(a[:, 2:], b[:, 2:])
    enclose = (erb - elt).clamp(min=0).prod(1) + 1e-7
    return iou - (enclose - union) / enclose, iou


@torch.no_grad()
def predict(net, x, conf=0.01, iou=0.6, max_det=100):
    boxes, logits = decode(net(x))
    scores = torch.sigmoid(logits)
    out = []
    for b, s in zip(boxes, scores):
        best, cls = s.max(1)
        keep = best > conf
        out.append(nms(b[keep].numpy(), best[keep].numpy(), cls[keep].numpy(), iou, max_det))
    return out


def evaluate(net, images, labels, nc, batch=32):
    net.eval()
    h, w = images.shape[1:3]
    dets, truths = [], []
    for i in range(0, len(images), batch):
        x = torch.from_numpy(images[i:i + batch]).permute(0, 3, 1, 2).float() / 255.0
        dets.extend(predict(net, x))
    for lab in labels:
        truths.append(to_pixels(lab, w, h))
    return mean_ap(dets, truths, nc, 0.5)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--train", required=True)
    ap.add_argument("--val", required=True)
    ap.add_argument("--out", required=True, help="MODEL.onnx")
    ap.add_argument("--epochs", type=int, default=16)
    ap.add_argument("--batch", type=int, default=32)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--minutes", type=float, default=0, help="stop after this long (0: no limit)")
    args = ap.parse_args()

    torch.manual_seed(args.seed)
    rng = random.Random(args.seed)
    torch.set_num_threads(args.threads)
    t0 = time.time()
    names, train_x, train_y = load_split(args.train)
    val_names, val_x, val_y = load_split(args.val)
    if names != val_names:
        sys.exit("train.py: the two folders name different classes")
    nc = len(names)
    h, w = train_x.shape[1:3]
    if h % 16 or w % 16:
        sys.exit(f"train.py: {w}x{h}: the image's sides must be multiples of 16")
    print(f"train.py: {len(train_x)} training and {len(val_x)} validation images of {w}x{h}, classes {names}",
          flush=True)

    centres = torch.cat([cell_centres(h // s, w // s, s, "cpu") for s in STRIDES])
    strides = torch.cat([torch.full(((h // s) * (w // s),), float(s)) for s in STRIDES])
    net = Detector(nc)
    params = sum(p.numel() for p in net.parameters())
    opt = torch.optim.AdamW(net.parameters(), lr=args.lr, weight_decay=5e-4)
    steps_per_epoch = math.ceil(len(train_x) / args.batch)
    total = args.epochs * steps_per_epoch
    warm = min(300, total // 10)
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt, lambda k: min(1.0, (k + 1) / max(1, warm)) * (0.02 + 0.98 * 0.5 * (1 + math.cos(math.pi * k / total))))
    history = []
    order = list(range(len(train_x)))
    for epoch in range(args.epochs):
        net.train()
        rng.shuffle(order)
        sums = [0.0, 0.0, 0.0]
        for k in range(0, len(order), args.batch):
            xs, ts = [], []
            for i in order[k:k + args.batch]:
                x, b = augment(train_x[i], to_pixels(train_y[i], w, h), rng)
                xs.append(x)
                ts.append(assign(b, centres, strides, nc))
            x = torch.stack(xs)
            targets = tuple(torch.cat([t[j] for t in ts]) for j in range(3))
            outputs = net(x)
            loss, l_cls, l_box = batch_loss(outputs, targets)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(net.parameters(), 10.0)
            opt.step()
            sched.step()
            sums[0] += float(loss)
            sums[1] += l_cls
            sums[2] += l_box
        elapsed = (time.time() - t0) / 60
        row = {"epoch": epoch + 1, "loss": sums[0] / steps_per_epoch, "cls": sums[1] / steps_per_epoch,
               "box": sums[2] / steps_per_epoch, "minutes": round(elapsed, 2)}
        if (epoch + 1) % 5 == 0 or epoch + 1 == args.epochs:
            row["val_map50"], _ = evaluate(net, val_x, val_y, nc)
        history.append(row)
        print("train.py: " + json.dumps(row), flush=True)
        if args.minutes and elapsed > args.minutes:
            print(f"train.py: stopping after {elapsed:.1f} minutes (--minutes {args.minutes})", flush=True)
            break

    map50, per_class = evaluate(net, val_x, val_y, nc)
    net.eval()
    export_onnx(net, h, w, args.out)
    stem = os.path.splitext(args.out)[0]
    with open(stem + ".names.tmp", "w") as f:
        f.write("\n".join(names) + "\n")
    os.replace(stem + ".names.tmp", stem + ".names")
    figures = {"parameters": params, "input": [w, h], "classes": names, "train_images": len(train_x),
               "val_images": len(val_x), "epochs": len(history), "minutes": round((time.time() - t0) / 60, 2),
               "threads": args.threads, "val_map50": map50,
               "val_ap50": {names[c]: per_class[c] for c in range(nc)}, "history": history,
               "command": " ".join(sys.argv)}
    with open(stem + ".json.tmp", "w") as f:
        json.dump(figures, f, indent=1)
    os.replace(stem + ".json.tmp", stem + ".json")
    print("train.py: " + json.dumps({k: figures[k] for k in ("val_map50", "val_ap50", "minutes", "parameters")}))


def batch_loss(outputs, targets):
    """Quality focal loss on the classes (a positive's target is its IoU, so
    scores rank boxes by how well they fit) and GIoU on the positives' boxes.
    The batch is flattened: decode gives [B, N, ...], targets are [B*N, ...]."""
    boxes, logits = decode(outputs)
    boxes, logits = boxes.reshape(-1, 4), logits.reshape(-1, logits.shape[-1])
    cls_t, box_t, pos = targets
    n_pos = max(1.0, float(pos.sum()))
    with torch.no_grad():
        t = cls_t.clone()
        if pos.any():
            _, iou = giou(boxes[pos], box_t[pos])
            t[pos] = cls_t[pos] * iou.clamp(min=0.05)[:, None]
    p = torch.sigmoid(logits)
    bce = F.binary_cross_entropy_with_logits(logits, t, reduction="none")
    l_cls = (bce * (p - t).abs().pow(2.0)).sum() / n_pos
    l_box = torch.zeros(())
    if pos.any():
        g, _ = giou(boxes[pos], box_t[pos])
        l_box = (1.0 - g).sum() / n_pos
    return l_cls + 2.0 * l_box, float(l_cls), float(l_box)


if __name__ == "__main__":
    main()
