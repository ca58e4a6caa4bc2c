"""Non-maximum suppression and mAP@IoU (VOC's all-point interpolation), as
engine/perception's C++ scoring computes them."""
import numpy as np


def box_iou(a, b):
    """IoU between boxes a [N, 4] and b [M, 4] (x0 y0 x1 y1)."""
    lt = np.maximum(a[:, None, :2], b[None, :, :2])
    rb = np.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = np.clip(rb - lt, 0, None).prod(-1)
    aa = np.clip(a[:, 2:] - a[:, :2], 0, None).prod(-1)
    ab = np.clip(b[:, 2:] - b[:, :2], 0, None).prod(-1)
    return inter / (aa[:, None] + ab[None, :] - inter + 1e-9)


def nms(boxes, scores, classes, iou, max_det):
    """Per-class NMS; rows [class, score, x0, y0, x1, y1]."""
    out = []
    for c in np.unique(classes):
        m = classes == c
        b, s = boxes[m], scores[m]
        order = np.argsort(-s)
        b, s = b[order], s[order]
        keep = []
        alive = np.ones(len(b), bool)
        for i in range(len(b)):
            if not alive[i]:
                continue
            keep.append(i)
            if i + 1 < len(b):
                alive[i + 1:] &= box_iou(b[i:i + 1], b[i + 1:])[0] <= iou
        for i in keep:
            out.append([c, s[i], *b[i]])
    out.sort(key=lambda r: -r[1])
    return np.array(out[:max_det], np.float32).reshape(-1, 6)


def mean_ap(detections, truths, nc, iou=0.5):
    """detections: per image [K, 6] (class, score, box); truths: per image
    [M, 5] (class, box). Returns (mAP over the classes that have truth, AP per class)."""
    aps = []
    for c in range(nc):
        scored = []
        n_truth = 0
        for d, t in zip(detections, truths):
            tc = t[t[:, 0] == c][:, 1:]
            n_truth += len(tc)
            dc = d[d[:, 0] == c]
            used = np.zeros(len(tc), bool)
            for row in dc[np.argsort(-dc[:, 1])]:
                hit = False
                if len(tc):
                    ious = box_iou(row[None, 2:], tc)[0]
                    ious[used] = -1
                    j = int(np.argmax(ious))
                    if ious[j] >= iou:
                        used[j] = True
                        hit = True
                scored.append((row[1], hit))
        if n_truth == 0:
            aps.append(float("nan"))
            continue
        scored.sort(key=lambda r: -r[0])
        tp = np.cumsum([h for _, h in scored]) if scored else np.zeros(0)
        fp = np.cumsum([not h for _, h in scored]) if scored else np.zeros(0)
        recall = tp / n_truth
        precision = tp / np.maximum(tp + fp, 1e-9)
        mrec = np.concatenate([[0], recall, [1]])
        mpre = np.concatenate([[1], precision, [0]])
        for i in range(len(mpre) - 2, -1, -1):
            mpre[i] = max(mpre[i], mpre[i + 1])
        steps = np.where(mrec[1:] != mrec[:-1])[0]
        aps.append(float(np.sum((mrec[steps + 1] - mrec[steps]) * mpre[steps + 1])))
    valid = [a for a in aps if not np.isnan(a)]
    return (float(np.mean(valid)) if valid else 0.0), aps
