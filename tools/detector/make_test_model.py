#!/usr/bin/python3
"""Writes tiny ONNX models whose output is a fixed YOLO tensor, for the
detector loader's tests (tests/perception): one 1x1 convolution with zero
weights, a stride as large as the input and the tensor as its bias, then a
reshape (ops OpenCV 4.6 runs), so it "detects" the same boxes on any image.

    make_test_model.py --layout v5|v8|bad --input WxH --out M.onnx

Boxes (input pixels, cx cy w h, class, score): (100, 80, 40, 60) class 1
score 0.9; (200, 150, 30, 30) class 0 score 0.6; (60, 60, 20, 20) class 2
score 0.1 (under any sensible threshold); and a duplicate of the first box
shifted 2 px with score 0.8 (NMS removes it). Three classes.
"""
import argparse

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

BOXES = [(100, 80, 40, 60, 1, 0.9), (200, 150, 30, 30, 0, 0.6), (60, 60, 20, 20, 2, 0.1), (102, 80, 40, 60, 1, 0.8)]
NC = 3


def table(layout):
    n = 8  # four real rows, four empty ones
    if layout == "v8":
        t = np.zeros((1, 4 + NC, n), np.float32)
        for i, (cx, cy, w, h, c, s) in enumerate(BOXES):
            t[0, :4, i] = (cx, cy, w, h)
            t[0, 4 + c, i] = s
        return t
    if layout == "v5":
        t = np.zeros((1, n, 5 + NC), np.float32)
        for i, (cx, cy, w, h, c, s) in enumerate(BOXES):
            t[0, i, :4] = (cx, cy, w, h)
            t[0, i, 4] = 1.0  # objectness
            t[0, i, 5 + c] = s
        return t
    return np.zeros((1, 7, 7), np.float32)  # neither layout for three classes


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--layout", choices=["v5", "v8", "bad"], required=True)
    ap.add_argument("--input", default="320x240")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    w, h = (int(v) for v in a.input.split("x"))
    t = table(a.layout)
    bias = numpy_helper.from_array(t.reshape(-1), "bias")
    weight = numpy_helper.from_array(np.zeros((t.size, 3, 1, 1), np.float32), "weight")
    shape = numpy_helper.from_array(np.array(t.shape, np.int64), "shape")
    nodes = [
        helper.make_node("Conv", ["images", "weight", "bias"], ["flat"], kernel_shape=[1, 1], strides=[h, w]),
        helper.make_node("Reshape", ["flat", "shape"], ["output0"]),
    ]
    graph = helper.make_graph(nodes, "yolo_test", [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, h, w])],
                              [helper.make_tensor_value_info("output0", TensorProto.FLOAT, list(t.shape))],
                              initializer=[weight, bias, shape])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 12)])
    model.ir_version = 7
    onnx.checker.check_model(model)
    onnx.save(model, a.out)


if __name__ == "__main__":
    main()
