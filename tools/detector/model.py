"""A small single-stage, anchor-free detector in the YOLO family.

Backbone of strided 3x3 convolutions and cross-stage residual blocks (as
YOLOv5/v8's C3/C2f), a top-down neck, and a decoupled head on two levels
(strides 8 and 16). Each cell predicts the distances from its centre to the
box's four sides (in strides, through softplus) and one logit per class.

Exported for OpenCV's DNN module in YOLOv8's output layout: one tensor
[1, 4 + classes, cells] holding cx, cy, w, h in input pixels and the class
scores after the sigmoid, so engine/perception/yolo_detector.cc reads our
model and a user's YOLOv8 export the same way.
"""
import torch
import torch.nn as nn
import torch.nn.functional as F

STRIDES = (8, 16)


def conv(cin, cout, k=3, s=1):
    return nn.Sequential(nn.Conv2d(cin, cout, k, s, k // 2, bias=False), nn.BatchNorm2d(cout), nn.SiLU(inplace=True))


class Bottleneck(nn.Module):
    def __init__(self, c):
        super().__init__()
        self.a = conv(c, c, 3)
        self.b = conv(c, c, 3)

    def forward(self, x):
        return x + self.b(self.a(x))


class CSP(nn.Module):
    """Cross-stage partial block (YOLOv5's C3): two 1x1 branches, n
    bottlenecks on one, merged by a 1x1. No Split: OpenCV 4.6's importer
    mishandles the residual adds behind one (YOLOv8's C2f)."""

    def __init__(self, cin, cout, n=1):
        super().__init__()
        h = cout // 2
        self.a = conv(cin, h, 1)
        self.b = conv(cin, h, 1)
        self.blocks = nn.Sequential(*(Bottleneck(h) for _ in range(n)))
        self.merge = conv(2 * h, cout, 1)

    def forward(self, x):
        return self.merge(torch.cat([self.blocks(self.a(x)), self.b(x)], 1))


class Head(nn.Module):
    def __init__(self, c, nc):
        super().__init__()
        self.box = nn.Sequential(conv(c, c, 3), nn.Conv2d(c, 4, 1))
        self.cls = nn.Sequential(conv(c, c, 3), nn.Conv2d(c, nc, 1))
        nn.init.constant_(self.cls[-1].bias, -4.6)  # prior 0.01

    def forward(self, x):
        return self.box(x), self.cls(x)


class Detector(nn.Module):
    def __init__(self, nc, width=(12, 24, 48, 96)):
        super().__init__()
        c1, c2, c3, c4 = width
        self.nc = nc
        self.stem = nn.Sequential(conv(3, c1, 3, 2), conv(c1, c2, 3, 2))  # /4
        self.p3 = nn.Sequential(conv(c2, c3, 3, 2), CSP(c3, c3, 2))  # /8
        self.p4 = nn.Sequential(conv(c3, c4, 3, 2), CSP(c4, c4, 2))  # /16
        self.ctx = nn.Sequential(conv(c4, c4, 3, 2), CSP(c4, c4, 1))  # /32, context only
        self.lat4 = CSP(2 * c4, c4, 1)
        self.lat3 = CSP(c3 + c4, c3, 1)
        self.head3 = Head(c3, nc)
        self.head4 = Head(c4, nc)

    def forward(self, x):
        """Raw outputs per level: [(box [B,4,H,W], cls [B,nc,H,W]), ...]."""
        s = self.stem(x)
        p3 = self.p3(s)
        p4 = self.p4(p3)
        c = self.ctx(p4)
        n4 = self.lat4(torch.cat([p4, F.interpolate(c, size=p4.shape[-2:], mode="nearest")], 1))
        n3 = self.lat3(torch.cat([p3, F.interpolate(n4, size=p3.shape[-2:], mode="nearest")], 1))
        return [self.head3(n3), self.head4(n4)]


def cell_centres(h, w, stride, device):
    ys, xs = torch.meshgrid(torch.arange(h, device=device), torch.arange(w, device=device), indexing="ij")
    return torch.stack([(xs + 0.5) * stride, (ys + 0.5) * stride], -1).reshape(-1, 2).float()


def decode(outputs, centres=None):
    """Boxes (x0, y0, x1, y1 in pixels) [B, N, 4] and class logits [B, N, nc].

    `centres`: the cells' centres per level, precomputed (the export bakes
    them in as constants: OpenCV's importer needs no Range or meshgrid)."""
    boxes, logits = [], []
    for i, ((box, cls), stride) in enumerate(zip(outputs, STRIDES)):
        b, _, h, w = box.shape
        c = cell_centres(h, w, stride, box.device) if centres is None else centres[i]
        d = F.softplus(box).permute(0, 2, 3, 1).reshape(b, -1, 4) * stride
        boxes.append(torch.cat([c - d[..., :2], c + d[..., 2:]], -1))
        logits.append(cls.permute(0, 2, 3, 1).reshape(b, h * w, -1))
    return torch.cat(boxes, 1), torch.cat(logits, 1)


class Export(nn.Module):
    """The network with YOLOv8's output: [1, 4 + nc, N], cx cy w h + scores.

    Written in ops OpenCV 4.6's ONNX importer runs: the side distances go to
    (cx, cy, w, h) through a fixed 1x1 convolution, and the cells' centres
    and strides are constants of the very shape they are added to (the
    importer does not broadcast). No transposes: channels first throughout."""

    def __init__(self, net, height, width):
        super().__init__()
        self.net = net
        mix = torch.tensor([[-0.5, 0, 0.5, 0], [0, -0.5, 0, 0.5], [1.0, 0, 1.0, 0], [0, 1.0, 0, 1.0]])
        self.mix = nn.Conv2d(4, 4, 1, bias=False)
        self.mix.weight.data.copy_(mix.view(4, 4, 1, 1))
        self.shapes = []
        for i, s in enumerate(STRIDES):
            h, w = height // s, width // s
            c = cell_centres(h, w, s, "cpu").t()  # [2, HW]
            self.register_buffer(f"offset{i}", torch.cat([c, torch.zeros(2, h * w)]).unsqueeze(0))
            self.register_buffer(f"scale{i}", torch.full((1, 4, h * w), float(s)))
            self.shapes.append(h * w)

    def forward(self, x):
        levels = []
        for i, (box, cls) in enumerate(self.net(x)):
            n = self.shapes[i]
            xywh = self.mix(F.softplus(box)).reshape(1, 4, n) * getattr(self, f"scale{i}") + getattr(self, f"offset{i}")
            levels.append(torch.cat([xywh, torch.sigmoid(cls).reshape(1, -1, n)], 1))
        return torch.cat(levels, 2)


def export_onnx(net, height, width, path):
    """Exports `net` for OpenCV's DNN module (opset 12) to `path`."""
    import onnx

    tmp = path + ".tmp"
    torch.onnx.export(Export(net, height, width).eval(), torch.zeros(1, 3, height, width), tmp, opset_version=12,
                      input_names=["images"], output_names=["output0"], do_constant_folding=True)
    # torch shares equal constants through Identity nodes, which OpenCV 4.6
    # cannot read: give each its own copy of the constant instead.
    model = onnx.load(tmp)
    inits = {i.name: i for i in model.graph.initializer}
    for node in list(model.graph.node):
        if node.op_type == "Identity" and node.input[0] in inits:
            copy = onnx.TensorProto()
            copy.CopyFrom(inits[node.input[0]])
            copy.name = node.output[0]
            model.graph.initializer.append(copy)
            model.graph.node.remove(node)
    onnx.checker.check_model(model)
    onnx.save(model, tmp)
    import os

    os.replace(tmp, path)
