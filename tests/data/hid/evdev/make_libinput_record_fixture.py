#!/usr/bin/env python3
"""Writes intuos_pro_m_libinput_record.yml: the pen of intuos_pro_m_evemu_1_3.txt (the same
device, the same two strokes, from make_evemu_1_3_fixture.py) as `libinput record --all` 1.22
writes it (libinput's tools/libinput-record.c, file version 1): the header, the system, two
devices (the tablet's pad first, which has no pen, then the pen), each with its evdev
description comments, name, id, codes, absinfo, properties, hid descriptor bytes, udev
properties and quirks, then the events: `evdev` frames with their comments, `# Current time`
lines and one `libinput` entry (as `--with-libinput` adds), which readers skip. Times start at
the first event, as libinput record writes them. Synthesized, not captured.

    python3 make_libinput_record_fixture.py > intuos_pro_m_libinput_record.yml
"""
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import make_evemu_1_3_fixture as evemu  # noqa: E402

GROUP = "LIBINPUT_DEVICE_GROUP=3/56a/357:usb-0000:00:14.0-2"
PAD_KEYS = {256: "BTN_0", 257: "BTN_1", 258: "BTN_2", 259: "BTN_3", 331: "BTN_STYLUS"}


def pen_events():
    """The evemu fixture's events as (sec, usec, type, code, value, comment), from time zero."""
    out, first = [], None
    for line in evemu.events():
        m = re.match(r"E: (\d+)\.(\d{6}) ([0-9a-f]{4}) ([0-9a-f]{4}) (-?\d+)\t# (.*)", line)
        t = int(m.group(1)) * 1000000 + int(m.group(2))
        first = t if first is None else first
        t -= first
        out.append((t // 1000000, t % 1000000, int(m.group(3), 16), int(m.group(4), 16), int(m.group(5)),
                    m.group(6)))
    return out


def description(name, ident, keys, absinfo):
    d = ["# Name: %s" % name, "# ID: bus 0x%x vendor 0x%x product 0x%x version 0x%x" % ident,
         "# Supported Events:", "# Event type 0 (EV_SYN)", "# Event type 1 (EV_KEY)"]
    d += ["#   Event code %d (%s)" % (c, n) for c, n in sorted(keys.items())]
    d.append("# Event type 3 (EV_ABS)")
    for code, axis, lo, hi, fuzz, flat, res in absinfo:
        d += ["#   Event code %d (%s)" % (code, axis), "#       Value        0", "#       Min   %8d" % lo,
              "#       Max   %8d" % hi, "#       Fuzz  %8d" % fuzz, "#       Flat  %8d" % flat,
              "#       Resolution %3d" % res]
    d += ["# Event type 4 (EV_MSC)", "#   Event code 0 (MSC_SERIAL)", "# Properties:"]
    return ["      " + line for line in d]


def device(node, name, ident, keys, absinfo, events, udev):
    out = ["- node: %s" % node, "  evdev:"] + description(name, ident, keys, absinfo)
    out += ["      name: \"%s\"" % name, "      id: [%d, %d, %d, %d]" % ident, "      codes:",
            "        0: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15] # EV_SYN",
            "        1: [%s] # EV_KEY" % ", ".join(str(k) for k in sorted(keys)),
            "        3: [%s] # EV_ABS" % ", ".join(str(a[0]) for a in absinfo), "        4: [0] # EV_MSC",
            "      absinfo:"]
    out += ["        %d: [%d, %d, %d, %d, %d]" % (a[0], a[2], a[3], a[4], a[5], a[6]) for a in absinfo]
    out += ["      properties: [0]", "  hid: [", "    0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x10, 0xc0", "  ]",
            "  udev:", "    properties:"] + ["    - " + p for p in udev] + ["  quirks:", "  events:"]
    return out + events


def frames(events):
    out, frame, last = ["  # Current time is 14:02:11"], [], 0
    for sec, usec, kind, code, value, comment in events:
        frame.append("    - [%3d, %6d, %3d, %3d, %7d] # %s" % (sec, usec, kind, code, value, comment))
        if kind == 0 and code == 0:
            out += ["  - evdev:"] + frame
            frame = []
            if len([line for line in out if line == "  - evdev:"]) == 2:  # one libinput event, as --with-libinput interleaves them
                out += ["  - libinput:", "    - {time: %d.%06d, type: TABLET_TOOL_PROXIMITY, proximity: in, "
                        "axes: \"xy\", tool: \"pen\"}" % (sec, usec)]
            if sec > last:
                out.append("  # Current time is 14:02:%02d" % (11 + sec))
                last = sec
    return out


def main():
    header = ["# libinput record", "version: 1", "ndevices: 2", "libinput:", "  version: \"1.22.1\"",
              "  git: \"unknown\"", "system:", "  os: \"debian:12\"", "  kernel: \"6.1.0-28-amd64\"",
              "  dmi: \"dmi:bvnLENOVO:bvrN2HET77W:svnLENOVO:pn20QD:\"", "devices:"]
    pad_abs = [(0, "ABS_X", 0, 1, 0, 0, 0), (1, "ABS_Y", 0, 1, 0, 0, 0), (8, "ABS_WHEEL", 0, 71, 0, 0, 0),
               (40, "ABS_MISC", 0, 0, 0, 0, 0)]
    pad = device("/dev/input/event17", "Wacom Intuos Pro M Pad", (3, 0x56a, 0x357, 0x110), PAD_KEYS, pad_abs, [],
                 ["ID_INPUT=1", "ID_INPUT_TABLET=1", "ID_INPUT_TABLET_PAD=1", GROUP])
    pen = device("/dev/input/event16", "Wacom Intuos Pro M Pen", (3, 0x56a, 0x357, 0x110), evemu.KEYS, evemu.ABS,
                 frames(pen_events()), ["ID_INPUT=1", "ID_INPUT_TABLET=1", GROUP])
    print("\n".join(header + ["  " + line if line else line for line in pad + pen]))


if __name__ == "__main__":
    main()
