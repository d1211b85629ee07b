"""Hostile flag values: every one is exit 2 naming the flag, with numbers as the user wrote them; sizes past
what the GL implementation or the frame budget allows are refused before allocating (docs/CLI.md)."""
import os

from hostile import Case

CASES = [
    Case("size_12000_squared", ["render", "-o", "out.png", "--size", "12000x12000"], exit=2,
         stderr=r"^quatview: error: --size: 12000x12000 needs 5760000000 bytes of frame memory, more than the "
                r"limit of 1073741824 \(--max-frame-bytes\)\n$", max_rss_mib=100),
    Case("size_100000x1", ["render", "-o", "out.png", "--size", "100000x1"], exit=2,
         stderr=r"^quatview: error: --size: \"100000x1\" is not WxH with W and H whole numbers from 1 to 16384\n$"),
    Case("size_past_int", ["render", "-o", "out.png", "--size", "2147483648x1"], exit=2,
         stderr=r"\"2147483648x1\" is not WxH", not_in_output=["-2147483648"]),
    Case("size_at_max_width", ["render", "-o", "out.png", "--size", "16384x8"], exit=0, may_change=["out.png"],
         one_line=False),
    Case("verify_size_past_budget", ["verify", "--axis-angle", "0,1,0,30", "--size", "9000x9000"], exit=2,
         stderr=r"^quatview: error: --size: 9000x9000 needs [0-9]+ bytes of frame memory, more than the limit"),
    Case("tolerance_not_whole", ["compare", "a.png", "b.png", "--tolerance", "3.5"], exit=2,
         stderr=r"^quatview: error: --tolerance: \"3\.5\" is not a whole number from 0 to 255\n$"),
    Case("max_fraction_range", ["compare", "a.png", "b.png", "--max-fraction", "1.5"], exit=2,
         stderr=r"^quatview: error: --max-fraction: 1\.5 is out of range \(0 to 1\)\n$",
         not_in_output=["0.000000"]),
    Case("frames_huge", ["render", "--turntable", "99999999999999999999", "-o", "f_%d.png"], exit=2,
         stderr=r"^quatview: error: --turntable: \"99999999999999999999\" is not a whole number from 1 to 1000000\n$"),
    Case("frames_negative", ["render", "--turntable", "-3", "-o", "f_%d.png"], exit=2,
         stderr=r"^quatview: error: --turntable: \"-3\" is not a whole number"),
    Case("bits_bad", ["render", "-o", "out.png", "--bits", "12"], exit=2,
         stderr=r"^quatview: error: --bits: \"12\" is not 8 or 16\n$"),
    Case("max_error_nan", ["verify", "--axis-angle", "0,1,0,30", "--max-error-deg", "nan"], exit=2,
         stderr=r"^quatview: error: --max-error-deg: "),
    Case("max_image_bytes_bad", ["compare", "a.png", "b.png", "--max-image-bytes", "-1"], exit=2,
         stderr=r"^quatview: error: --max-image-bytes: \"-1\" is not a whole number"),
    Case("max_frame_bytes_bad", ["render", "-o", "o.png", "--max-frame-bytes", "1e9"], exit=2,
         stderr=r"^quatview: error: --max-frame-bytes: \"1e9\" is not a whole number"),
    Case("limit_unknown", ["info", "--limit", "bogus=1"], exit=2,
         stderr=r"^quatview: error: --limit: \"bogus\" is no limit; the limits are file-bytes, json-bytes, "
                r"extras-bytes, vertices, indices, triangles, draw-calls, image-bytes\n$"),
    Case("limit_not_a_number", ["render", "-o", "o.png", "--limit", "vertices=lots"], exit=2,
         stderr=r"^quatview: error: --limit: \"lots\" is not vertices=N with N a whole number"),
    Case("resource_dir_missing", ["validate", "m.gltf", "--resource-dir", "nowhere"], exit=2,
         stderr=r"^quatview: error: --resource-dir: \"nowhere\" does not exist \(it must be a directory\)\n$"),
    Case("resource_dir_fifo", ["info", "--resource-dir", "pipe"], exit=2,
         setup=lambda root: os.mkfifo(root / "pipe"),
         stderr=r"^quatview: error: --resource-dir: \"pipe\" is not a directory\n$"),
    # A FIFO named before the command word: stat'ed (is it a file or a mistyped command?), never opened.
    Case("fifo_before_command", ["rendr"], exit=2, setup=lambda root: os.mkfifo(root / "rendr"),
         stderr=r"^quatview: error: rendr: cannot open: a FIFO\n$"),
    Case("fifo_model_positional", ["model.glb", "--size", "64x64"], exit=2,
         setup=lambda root: os.mkfifo(root / "model.glb"),
         stderr=r"^quatview: error: model\.glb: cannot open: a FIFO\n$"),
]
