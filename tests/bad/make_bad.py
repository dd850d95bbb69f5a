#!/usr/bin/env python3
"""make_bad.py OUTDIR — writes the bad-input corpus of tests/bad into OUTDIR.

Nothing here is committed as data: the big and binary files (a 10 MB string,
100,000-deep nesting, GLB containers) are made on the fly from one small valid
triangle, each with one defect. Python 3 standard library only; the output is
deterministic. expected.txt, next to this script, lists every file with the
message it must give; run_bad.py runs one case.

  OUTDIR/models/   for gimbal-render SCENE --model FILE
  OUTDIR/secret.bin  a file just outside the models' folder, which the URI
                   cases try to reach
  OUTDIR/scenes/   for gimbal-render FILE
  OUTDIR/convert/  *.jsonl for gimbal-convert --batch (stdin), *.args for
                   gimbal-convert (one argument per line)
  OUTDIR/render/   *.args for gimbal-render (one argument per line)
  OUTDIR/recordings/  *.csv and *.bvh for gimbal-convert trace FILE, with the
                   arguments in FILE.args (one a line) after it where there is one

A file's data may also be FIFO (a named pipe is made) or Link(target) (a
symbolic link).
"""
import json
import os
import random
import struct
import sys

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "models"))
from make_fixtures import floats, pad4  # noqa: E402  (the good fixtures' helpers)


class Link:
    def __init__(self, target):
        self.target = target


FIFO = object()


# The triangle of tests/assets/gltf_builder.cpp: positions (bytes 0-35),
# normals (36-71), three uint16 indices (72-77), padded to 80 bytes.
def triangle():
    binary = floats([0, 0, 0, 1, 0, 0, 0, 1, 0]) + floats([0, 0, 1] * 3) + struct.pack("<4H", 0, 1, 2, 0)
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 6},
        ],
        "buffers": [{"byteLength": 80}],
    }
    return doc, bytearray(binary)


def glb(json_text, binary):
    if isinstance(json_text, dict):
        json_text = json.dumps(json_text)
    j = pad4(json_text.encode(), b" ")
    out = struct.pack("<II", len(j), 0x4E4F534A) + j
    if binary is not None:
        b = pad4(bytes(binary))
        out += struct.pack("<II", len(b), 0x004E4942) + b
    return struct.pack("<III", 0x46546C67, 2, 12 + len(out)) + out


def external(uri):
    """A .gltf whose only buffer is the file at `uri`."""
    doc, _ = triangle()
    doc["buffers"][0]["uri"] = uri
    return json.dumps(doc)


def models(out):
    files = {}
    rng = random.Random(7)
    doc, binary = triangle()
    good = glb(doc, binary)

    files["empty.glb"] = b""
    files["random.glb"] = bytes([0x80]) + bytes(rng.randrange(256) for _ in range(4095))
    files["random.gltf"] = files["random.glb"]
    files["truncated.glb"] = good[: len(good) // 2]
    files["wrong_magic.glb"] = b"glTX" + good[4:]
    chunk = bytearray(good)
    struct.pack_into("<I", chunk, 12, 5000)
    files["json_chunk_past_end.glb"] = bytes(chunk)

    def edited(change, binary_change=None):
        d, b = triangle()
        change(d)
        if binary_change:
            binary_change(b)
        return glb(d, b)

    files["accessor_count_past_buffer.glb"] = edited(lambda d: d["accessors"][0].update(count=3000))
    files["buffer_view_past_buffer.glb"] = edited(lambda d: d["bufferViews"][1].update(byteLength=3600))
    files["accessor_index_out_of_range.glb"] = edited(
        lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(POSITION=7))
    files["indices_past_vertex_count.glb"] = edited(lambda d: None, lambda b: b.__setitem__(76, 3))

    def image_past_buffer(d):
        d["images"] = [{"bufferView": 3, "mimeType": "image/png"}]
        d["textures"] = [{"source": 0}]
        d["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        d["meshes"][0]["primitives"][0]["material"] = 0
        d["bufferViews"].append({"buffer": 0, "byteOffset": 1000000000, "byteLength": 100})
    files["image_buffer_view_past_buffer.glb"] = edited(image_past_buffer)
    files["bogus_component_type.glb"] = edited(lambda d: d["accessors"][0].update(componentType=5124))
    files["two_gigabyte_buffer.glb"] = edited(lambda d: d["buffers"][0].update(byteLength=2000000000))
    files["zero_quaternion.glb"] = edited(lambda d: d["nodes"][0].update(rotation=[0, 0, 0, 0]))

    files["dotdot_uri.gltf"] = external("../secret.bin")
    files["absolute_uri.gltf"] = external(os.path.join(os.path.abspath(out), "secret.bin"))
    files["percent_encoded_uri.gltf"] = external("%2e%2e/secret.bin")
    files["shell_command_uri.gltf"] = external("$(touch pwned).bin")

    deep = '{"asset": {"version": "2.0"}, "extras": ' + "[" * 100000 + "]" * 100000 + "}"
    files["deep_extras.gltf"] = deep
    files["deep_extras.glb"] = glb(deep, None)
    files["fifo.glb"] = FIFO
    files["fifo.bin"] = FIFO
    files["fifo_buffer.gltf"] = external("fifo.bin")
    files["nul_after_json.gltf"] = json.dumps(triangle()[0]) + "\0 junk {{{{"
    overflow = json.dumps(triangle()[0]).replace('{"mesh": 0}', '{"mesh": 0, "translation": [1e400, 0, 0]}')
    files["overflowing_transform.glb"] = glb(overflow, binary)
    return files


SCENE = {"gimbal_lab_scene": 1, "euler": {"seq": "XYZ", "deg": [10, 20, 30]}}


def scene_with(**fields):
    s = dict(SCENE)
    s.update(fields)
    return json.dumps(s)


def scenes():
    rng = random.Random(11)
    files = {}
    files["empty.json"] = b""
    files["random.json"] = bytes(rng.randrange(256) for _ in range(4096))
    files["nan.json"] = '{"gimbal_lab_scene": 1, "euler": {"seq": "XYZ", "deg": [NaN, 0, 0]}}'
    files["infinity.json"] = '{"gimbal_lab_scene": 1, "euler": {"seq": "XYZ", "deg": [Infinity, 0, 0]}}'
    files["overflowing_number.json"] = '{"gimbal_lab_scene": 1, "euler": {"seq": "XYZ", "deg": [1e400, 0, 0]}}'
    files["wrong_type.json"] = scene_with(euler={"seq": "XYZ", "deg": "ten"})
    files["wrong_count.json"] = scene_with(euler={"seq": "XYZ", "deg": [1, 2]})
    files["unknown_sequence.json"] = scene_with(euler={"seq": "XXY", "deg": [1, 2, 3]})
    files["missing_version.json"] = json.dumps({"euler": SCENE["euler"]})
    files["wrong_version.json"] = scene_with(gimbal_lab_scene=2)
    files["duplicate_key.json"] = '{"gimbal_lab_scene": 1, "title": "a", "title": "b"}'
    files["ten_megabyte_string.json"] = scene_with(title="x" * (10 * 1024 * 1024))
    files["deep_nesting.json"] = '{"gimbal_lab_scene": 1, "later": ' + "[" * 100000 + "]" * 100000 + "}"
    files["not_an_object.json"] = "[1, 2, 3]"
    # Data after a NUL byte, which nlohmann's lexer takes for the end.
    files["nul_after_end.json"] = '{"gimbal_lab_scene": 1}\0 junk {{{{'
    # Text under the file's size limit that cost the renderer 1.6 GB.
    files["four_megabyte_title.json"] = scene_with(title="t" * (4 * 1024 * 1024 - 200))
    files["long_caption.json"] = scene_with(caption="c" * 1001)
    # Messages must stay short whatever they quote.
    files["unterminated_string.json"] = '{"gimbal_lab_scene": 1, "title": "' + "u" * (3 * 1024 * 1024)
    files["million_digits.json"] = '{"gimbal_lab_scene": 1, "euler": {"deg": [' + "9" * 1000000 + ', 0, 0]}}'
    # A scene names its model inside its own folder only.
    files["model_dotdot.json"] = scene_with(model="../secret.bin")
    files["model_absolute.json"] = scene_with(model="/etc/shadow")
    files["outside_link.glb"] = Link("../secret.bin")
    files["model_through_link.json"] = scene_with(model="outside_link.glb")
    # Only the models every program carries are named "builtin:".
    files["model_unknown_builtin.json"] = scene_with(model="builtin:zeppelin")
    files["fifo.json"] = FIFO
    return files


def convert():
    files = {}
    good = '{"quat": [1, 0, 0, 0]}'
    batch = {
        "batch_nan": '{"euler": {"seq": "XYZ", "deg": [NaN, 0, 0]}}',
        "batch_overflow": '{"quat": [1e400, 0, 0, 0]}',
        "batch_wrong_count": '{"quat": [1, 0, 0]}',
        "batch_unknown_sequence": '{"euler": {"seq": "XYX", "deg": [1, 2, 3]}, "to_seq": "ABC"}',
        "batch_two_inputs": '{"quat": [1, 0, 0, 0], "rotvec": [0, 0, 0]}',
        "batch_duplicate_key": '{"quat": [1, 0, 0, 0], "quat": [1, 0, 0, 0]}',
        "batch_missing_field": '{"axis_angle": {"axis": [0, 0, 1]}}',
        "batch_zero_axis": '{"axis_angle": {"axis": [0, 0, 0], "deg": 10}}',
        "batch_not_unit": '{"quat": [2, 0, 0, 0]}',
        "batch_deep": "[" * 100000 + "]" * 100000,
        "batch_empty_line": "",
        "batch_not_json": "\x80\xff garbage",
        "batch_nul": '{"quat": [1, 0, 0, 0]}\0garbage',
        "batch_unterminated": '{"quat": "' + "u" * 900000,
        "batch_million_digits": '{"quat": [' + "9" * 900000 + ', 0, 0, 0]}',
        "batch_tool_unknown": '{"from_tool": {"tool": "maya", "values": [0, 0, 0]}}',
        "batch_tool_order": '{"from_tool": {"tool": "threejs", "order": "xyz", "values": [0, 0, 0]}}',
        "batch_tool_count": '{"from_tool": {"tool": "gltf", "values": [0, 0, 1]}}',
        "batch_tool_not_unit": '{"from_tool": {"tool": "ros", "values": [0, 0, 0, 2]}}',
        "batch_tool_huge": '{"from_tool": {"tool": "unity", "values": [0, 1e300, 0]}}',
    }
    # Each bad line sits between two good ones: the answer must be on line 2
    # and the third line must still be converted.
    for name, line in batch.items():
        files[name + ".jsonl"] = good + "\n" + line + "\n" + good + "\n"
    files["batch_long_line.jsonl"] = good + "\n" + '{"quat": [' + " " * (2 * 1024 * 1024) + "1, 0, 0, 0]}\n" + good + "\n"
    args = {
        "args_unknown_flag": ["--quaternion", "1", "0", "0", "0"],
        "args_missing_value": ["--quat", "1", "0"],
        "args_nan": ["--quat", "nan", "0", "0", "0"],
        "args_overflow": ["--euler", "XYZ", "1e999", "0", "0"],
        "args_unknown_sequence": ["--euler", "XYQ", "1", "2", "3"],
        "args_two_inputs": ["--quat", "1", "0", "0", "0", "--rotvec", "0", "0", "0"],
        "args_not_unit": ["--quat", "0", "0", "0", "0"],
        "args_none": [],
        "args_million_digits": ["--quat", "9" * 100000, "0", "0", "0"],
        "args_tool_missing_value": ["--from-tool", "unreal", "0", "90"],
        "args_tool_nan": ["--from-tool", "aerospace", "0", "nan", "0"],
        "args_tool_fixed_order": ["--from-tool", "unity:ZXY", "0", "90", "0"],
        "args_trace_margin": ["trace", "motion.csv", "--margin", "100"],
        "args_trace_no_file": ["trace", "--seq", "ZYX"],
    }
    for name, values in args.items():
        files[name + ".args"] = "".join(v + "\n" for v in values)
    return files


def render():
    # gimbal-render's context options (src/headless/context.h). A device
    # index past the machine's list depends on the machine, so that case is
    # GimbalRender.DeviceCountsInEglsList, which reads the list first.
    args = {
        "render_backend_unknown": ["--backend", "vulkan", "--info"],
        "render_device_not_a_number": ["--device", "gpu0", "--info"],
        "render_device_negative": ["--device", "-1", "--info"],
        "render_device_past_the_limit": ["--device", "1024", "--info"],
        "render_device_with_osmesa": ["--backend", "osmesa", "--device", "0", "--info"],
    }
    return {name + ".args": "".join(v + "\n" for v in values) for name, values in args.items()}


# A valid arm of two joints (recording.h), each recording case one defect of it.
BVH_ARM = """HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Knee
  {
    OFFSET 0 -40 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
      OFFSET 0 -40 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.04
0 0 0 10 20 30 40 50 60
0 0 0 11 21 31 41 51 61
"""


def recordings():
    good = "t,w,x,y,z\n0,1,0,0,0\n"
    deep = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 0\n" + "".join(
        "JOINT j%d { OFFSET 0 0 0 CHANNELS 0\n" % n for n in range(1, 100000))
    files = {
        "csv_missing_column.csv": "t,w,x,y\n0,1,0,0\n",
        "csv_not_numeric.csv": good + "1,1,0,zero,0\n",
        "csv_nan.csv": good + "1,NaN,0,0,0\n",
        "csv_not_unit.csv": good + "1,0.9,0,0,0\n",
        "csv_zero_quaternion.csv": good + "1,0,0,0,0\n",
        "csv_time_backwards.csv": good + "2,1,0,0,0\n1,1,0,0,0\n",
        "csv_no_time.csv": "w,x,y,z\n1,0,0,0\n",
        "csv_euler_no_convention.csv": "t,a1,a2,a3\n0,10,20,30\n",
        "csv_euler_huge.csv": "t,XYZ_deg_1,XYZ_deg_2,XYZ_deg_3\n0,0,1e300,0\n",
        "csv_random.csv": bytes(random.Random(18).randrange(256) for _ in range(4096)),
        "csv_fifo.csv": FIFO,
        "bvh_unknown_channel.bvh": BVH_ARM.replace("Xrotation Yrotation Zrotation", "Xrotation Qrotation Zrotation"),
        "bvh_missing_joint.bvh": BVH_ARM,
        "bvh_missing_joint.bvh.args": "--joint\nAnkle\n",
        "bvh_short_motion.bvh": BVH_ARM.replace("Frames: 2", "Frames: 3"),
        "bvh_huge_frames.bvh": BVH_ARM.replace("Frames: 2", "Frames: 4000000000"),
        "bvh_many_frames_no_data.bvh": BVH_ARM.replace("Frames: 2", "Frames: 9999999"),
        "bvh_not_a_number.bvh": BVH_ARM.replace("41 51 61", "41 fifty 61"),
        "bvh_deep.bvh": deep,
        "bvh_truncated.bvh": BVH_ARM[:120],
        "recording.txt": good,
    }
    return files


def write(folder, files):
    os.makedirs(folder, exist_ok=True)
    for name, data in files.items():
        path = os.path.join(folder, name)
        if isinstance(data, Link) or data is FIFO:
            if os.path.lexists(path):
                os.remove(path)
            if data is FIFO:
                os.mkfifo(path)
            else:
                os.symlink(data.target, path)
            continue
        if isinstance(data, str):
            data = data.encode("utf-8", "surrogateescape")
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_bad.py OUTDIR")
    out = sys.argv[1]
    write(os.path.join(out, "models"), models(out))
    write(os.path.join(out, "scenes"), scenes())
    write(os.path.join(out, "convert"), convert())
    write(os.path.join(out, "render"), render())
    write(os.path.join(out, "recordings"), recordings())
    write(out, {"secret.bin": bytes(80)})


if __name__ == "__main__":
    main()
