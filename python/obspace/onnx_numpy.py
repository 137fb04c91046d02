"""A small evaluator of the ONNX models obspace deploy writes, with numpy
alone: for checking a policy.onnx where onnxruntime is not installed (a
robot's computer, an offline machine). It reads the protobuf itself and runs
the ops obspace writes (Gemm, Relu, Tanh, Add, Mul, Min, Max); any other op
or a model of another shape is refused with a ValueError."""

from __future__ import annotations

import struct
from typing import Dict, List, Tuple

import numpy as np


def _varint(b: bytes, i: int) -> Tuple[int, int]:
    v, shift = 0, 0
    while True:
        if i >= len(b):
            raise ValueError("ONNX model: truncated varint")
        c = b[i]
        i += 1
        v |= (c & 0x7F) << shift
        if not c & 0x80:
            return v, i
        shift += 7


def _fields(b: bytes):
    """(field number, wire type, value) of a protobuf message: value is an int
    (varint), bytes (length-delimited) or the 4/8 raw bytes."""
    i = 0
    while i < len(b):
        key, i = _varint(b, i)
        f, w = key >> 3, key & 7
        if w == 0:
            v, i = _varint(b, i)
        elif w == 2:
            n, i = _varint(b, i)
            v, i = b[i:i + n], i + n
        elif w == 5:
            v, i = b[i:i + 4], i + 4
        elif w == 1:
            v, i = b[i:i + 8], i + 8
        else:
            raise ValueError(f"ONNX model: wire type {w} not read")
        yield f, w, v


def _value_name(b: bytes) -> str:
    for f, w, v in _fields(b):
        if f == 1 and w == 2:
            return v.decode()
    return ""


def load(path: str):
    """(nodes, initializers, input name, output name, metadata) of a model file."""
    with open(path, "rb") as fh:
        model = fh.read()
    graph, meta = None, {}
    for f, w, v in _fields(model):
        if f == 7 and w == 2:
            graph = v
        elif f == 14 and w == 2:
            kv = {ff: vv.decode() for ff, ww, vv in _fields(v) if ww == 2}
            meta[kv.get(1, "")] = kv.get(2, "")
    if graph is None:
        raise ValueError(f"{path}: not an ONNX model (no graph)")
    nodes: List[dict] = []
    init: Dict[str, np.ndarray] = {}
    inputs, outputs = [], []
    for f, w, v in _fields(graph):
        if w != 2:
            continue
        if f == 1:
            node = {"in": [], "out": "", "op": "", "attrs": {}}
            for nf, nw, nv in _fields(v):
                if nf == 1:
                    node["in"].append(nv.decode())
                elif nf == 2:
                    node["out"] = nv.decode()
                elif nf == 4:
                    node["op"] = nv.decode()
                elif nf == 5:
                    name, val = "", None
                    for af, aw, av in _fields(nv):
                        if af == 1:
                            name = av.decode()
                        elif af == 3 and aw == 0:
                            val = av
                        elif af == 2 and aw == 5:
                            val = struct.unpack("<f", av)[0]
                    node["attrs"][name] = val
            nodes.append(node)
        elif f == 5:
            dims, name, data = [], "", b""
            for tf, tw, tv in _fields(v):
                if tf == 1 and tw == 0:
                    dims.append(tv)
                elif tf == 2 and tv != 1:
                    raise ValueError("ONNX model: an initializer is not float32")
                elif tf == 8:
                    name = tv.decode()
                elif tf == 9:
                    data = tv
            init[name] = np.frombuffer(data, dtype="<f4").reshape(dims)
        elif f == 11:
            inputs.append(_value_name(v))
        elif f == 12:
            outputs.append(_value_name(v))
    if len(inputs) != 1 or len(outputs) != 1:
        raise ValueError("ONNX model: not one input and one output")
    return nodes, init, inputs[0], outputs[0], meta


def run(path: str, obs) -> np.ndarray:
    """The model's output for a batch of inputs (n, obs_dim), as float32."""
    nodes, init, inp, out, _ = load(path)
    vals = dict(init)
    vals[inp] = np.asarray(obs, dtype=np.float32)
    for n in nodes:
        a = [vals[x] for x in n["in"]]
        op = n["op"]
        if op == "Gemm":
            if n["attrs"].get("transB") != 1 or "transA" in n["attrs"]:
                raise ValueError("ONNX model: Gemm other than A * B^T + C")
            r = (a[0].astype(np.float64) @ a[1].T.astype(np.float64) + a[2]).astype(np.float32)
        elif op == "Relu":
            r = np.maximum(a[0], 0)
        elif op == "Tanh":
            r = np.tanh(a[0])
        elif op in ("Add", "Mul", "Min", "Max"):
            r = {"Add": np.add, "Mul": np.multiply, "Min": np.minimum, "Max": np.maximum}[op](a[0], a[1])
        else:
            raise ValueError(f"ONNX model: op '{op}' is not one obspace writes")
        vals[n["out"]] = r.astype(np.float32)
    return vals[out]


def metadata(path: str) -> Dict[str, str]:
    """The model's metadata_props as a dict."""
    return load(path)[4]
