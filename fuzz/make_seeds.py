#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/TARGET/ from the shipped configs and tiny hand-made
samples (python3 fuzz/make_seeds.py; the MCAP seeds come from fuzz_mcap_make_seeds instead).
Seeds that name a chart name chart.yaml, the 4x3 chart the fuzzers write beside each input."""
import json
import pathlib
import re
import struct
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORPUS = ROOT / "fuzz" / "corpus"


def put(target, name, data):
    d = CORPUS / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def png(width, height, colour_type, rows):
    """A PNG of 8-bit rows (bytes per row = width x channels), no filtering."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows)
    ihdr = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


def chart_seeds():
    yaml = ("image: image.bin\nresolution: 100\norigin: [0, 0, 0]\nnegate: {neg}\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: {mode}\n")
    pgm = b"P5\n4 3\n255\n" + bytes([254] * 5 + [0] + [254] * 6)
    grey = png(4, 3, 0, [bytes([254, 254, 254, 254]), bytes([254, 0, 205, 254]),
                         bytes([254] * 4)])
    rgba = png(2, 2, 6, [bytes([255, 255, 255, 255, 0, 0, 0, 255]),
                         bytes([255, 255, 255, 255, 255, 255, 255, 0])])
    seeds = {"pgm_trinary": (yaml.format(neg=0, mode="trinary"), pgm),
             "png_grey_scale": (yaml.format(neg=0, mode="scale"), grey),
             "png_rgba_negate_raw": (yaml.format(neg=1, mode="raw"), rgba)}
    geo = (CHARTS / "zhoushan.yaml").read_text()
    geo = re.sub(r"(?m)^image:.*$", "image: image.bin", geo)
    seeds["shipped_geo_block"] = (geo, grey)
    for name, (text, image) in seeds.items():
        put("fuzz_chart", name, text.encode() + b"\n#IMAGE\n" + image)


def yaml_seeds(target, files, rewrite=lambda text: text):
    for f in files:
        put(target, f.parent.name + "_" + f.name, rewrite(f.read_text()))


def point_at_tiny_chart(text):
    text = re.sub(r"(?m)^(\s*chart:\s*).*$", r"\1chart.yaml", text)
    return re.sub(r"(?m)^(\s*-\s*)\S*charts/\S+\.yaml\s*$", r"\1chart.yaml", text)


def point_at_tiny_scenario(text):
    return re.sub(r"(?m)^(scenario:\s*).*$", r"\1scenario.yaml", text)


def tiny_model():
    """A two-layer MLP `actor` (2 inputs, 2 hidden, 2 outputs) in the model format."""
    arch = {"activation": "tanh", "conv_channels": [], "conv_kernel": 3, "conv_padding": 1,
            "conv_stride": 1, "hidden": [2], "output_dim": 2, "scalar_dim": 2}
    tensors = {"actor.head.bias": [2], "actor.head.weight": [2, 2],
               "actor.mlp.0.bias": [2], "actor.mlp.0.weight": [2, 2]}
    header = {"__metadata__": {"format": "usv-planning-model", "format_version": "1",
                               "networks": json.dumps(["actor"]),
                               "actor.architecture": json.dumps(arch, separators=(",", ":"))}}
    data, offset = b"", 0
    for name in sorted(tensors):
        n = 1
        for s in tensors[name]:
            n *= s
        header[name] = {"dtype": "F32", "shape": tensors[name],
                        "data_offsets": [offset, offset + 4 * n]}
        data += struct.pack("<%df" % n, *[0.25 * (i + 1) for i in range(n)])
        offset += 4 * n
    text = json.dumps(header, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 8)
    return struct.pack("<Q", len(text)) + text + data


def cdr_seeds():
    """XCDR1 little-endian samples; the first byte is the type index of fuzz_cdr.cpp."""
    class Cdr:
        def __init__(self):
            self.b = bytearray()
        def align(self, n):
            self.b += b"\x00" * (-len(self.b) % n)
        def put(self, fmt, *v):
            self.align(struct.calcsize(fmt[0]))
            self.b += struct.pack("<" + fmt, *v)
        def string(self, s):
            self.put("I", len(s) + 1)
            self.b += s.encode() + b"\x00"
    def header(c, frame="map"):
        c.put("i", 12); c.put("I", 34); c.string(frame)
    def pose(c):
        for v in (150.0, 250.0, 0.0, 0.0, 0.0, 0.0, 1.0):
            c.put("d", v)
    def meta(c, w, h):
        c.put("i", 1); c.put("I", 2); c.put("f", 100.0); c.put("I", w); c.put("I", h); pose(c)
    samples = {}
    c = Cdr(); c.put("i", 5); c.put("I", 6); samples["time"] = (0, c)
    c = Cdr(); header(c); samples["header"] = (2, c)
    c = Cdr(); header(c); pose(c); samples["pose_stamped"] = (6, c)
    c = Cdr(); header(c); meta(c, 3, 2); c.put("I", 6); c.b += bytes([0, 100, 0, 0, 0xFF, 0])
    samples["occupancy_grid"] = (8, c)
    c = Cdr(); header(c); c.put("I", 2); header(c); pose(c); header(c); pose(c)
    samples["path"] = (9, c)
    c = Cdr(); c.put("i", 1); c.put("I", 2); c.put("B", 20)
    for s in ("planner", "ready", "planner_app.cpp", "run"):
        c.string(s)
    c.put("I", 42); samples["log"] = (10, c)
    c = Cdr(); header(c); c.put("b", 0); c.put("H", 1); c.put("d", 30.0); c.put("d", 122.0)
    c.put("d", 0.0); [c.put("d", 0.0) for _ in range(9)]; c.put("B", 0)
    samples["nav_sat_fix"] = (12, c)
    c = Cdr(); header(c); c.put("I", 0); c.put("I", 3); c.put("i", 1); c.put("i", 2); pose(c)
    c.put("i", 3); c.put("i", 1); c.put("I", 400); c.put("B", 0xFF); samples["usv_state"] = (13, c)
    c = Cdr(); header(c); c.put("I", 0); c.put("I", 3); c.put("f", 153.0); meta(c, 3, 3)
    c.put("I", 9); c.b += bytes([0, 0, 100, 0, 0, 0, 0xFF, 0, 0]); c.put("f", 500.0)
    c.put("f", 0.5); samples["radar_scan"] = (14, c)
    c = Cdr(); header(c); c.put("I", 0); c.put("I", 3); c.put("B", 2); c.put("B", 0)
    c.string(""); samples["move_command"] = (15, c)
    c = Cdr(); header(c); c.put("I", 0); c.put("I", 3); c.put("B", 2); c.put("i", 1)
    c.put("i", 2); c.put("d", 4.998); c.put("d", 9.9); c.put("B", 0)
    for v in (0, 0, 3, 1):
        c.put("i", v)
    c.put("d", 241.4); c.put("B", 0); c.put("B", 0); c.string("ok")
    samples["episode_event"] = (16, c)
    for name, (index, c) in samples.items():
        put("fuzz_cdr", name, bytes([index]) + b"\x00\x01\x00\x00" + bytes(c.b))


CHARTS = ROOT / "config" / "charts"
if __name__ == "__main__":
    chart_seeds()
    yaml_seeds("fuzz_scenario", sorted((ROOT / "config" / "scenarios").glob("*.yaml")) +
               sorted((ROOT / "config" / "experiments").glob("*.yaml"))[:3], point_at_tiny_chart)
    yaml_seeds("fuzz_launch", sorted((ROOT / "config" / "launch").glob("*.yaml")))
    yaml_seeds("fuzz_planner_config", sorted((ROOT / "config" / "planners").glob("*.yaml")))
    yaml_seeds("fuzz_train_config", sorted((ROOT / "config" / "train").glob("*.yaml")),
               point_at_tiny_scenario)
    put("fuzz_model_file", "tiny_mlp.safetensors", tiny_model())
    yaml_seeds("fuzz_suite_config", sorted((ROOT / "config" / "suites").glob("*.yaml")))
    yaml_seeds("fuzz_experiment", [f for f in sorted((ROOT / "config" / "experiments").glob("*.yaml"))
                                   if f.read_text().lstrip().startswith("runs:") or "\nruns:" in f.read_text()])
    # Settings as `usv chart-generate --config` reads them, and a chart that verb wrote.
    put("fuzz_archipelago_config", "settings.yaml",
        "width: 48\nheight: 40\nresolution_m: 100\nland_share: 0.35\nfeature_cells: 6\n"
        "channels: 2\nbays: 2\nrocks: 8\nland_border: true\n")
    put("fuzz_archipelago_config", "chart_block.yaml",
        "image: a.png\nresolution: 250\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\nmode: trinary\nseed: 3\narchipelago:\n  width: 60\n  height: 50\n  feature_cells: 8\n")
    cdr_seeds()
