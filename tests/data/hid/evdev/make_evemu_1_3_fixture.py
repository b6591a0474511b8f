#!/usr/bin/env python3
"""Writes intuos_pro_m_evemu_1_3.txt: a whole evemu-record 1.3 recording of a pen tablet, every
line kind of the format (the `# ` description, N: I: P: B: A: L: S: and E: lines, the SYN_REPORT
comment lines), as evemu's evemu.c writes them. Synthesized, not captured: the device is a
Wacom Intuos Pro M pen as the kernel's wacom driver declares it (ranges, resolutions, keys),
drawing two strokes between a hover in and a hover out.

    python3 make_evemu_1_3_fixture.py > intuos_pro_m_evemu_1_3.txt
"""

KEYS = {320: "BTN_TOOL_PEN", 321: "BTN_TOOL_RUBBER", 322: "BTN_TOOL_BRUSH", 323: "BTN_TOOL_PENCIL",
        324: "BTN_TOOL_AIRBRUSH", 326: "BTN_TOOL_MOUSE", 327: "BTN_TOOL_LENS", 330: "BTN_TOUCH",
        331: "BTN_STYLUS", 332: "BTN_STYLUS2", 329: "BTN_STYLUS3"}
ABS = [(0x00, "ABS_X", 0, 44800, 4, 0, 200), (0x01, "ABS_Y", 0, 29600, 4, 0, 200),
       (0x02, "ABS_Z", -900, 899, 0, 0, 287), (0x05, "ABS_RZ", -900, 899, 0, 0, 287),
       (0x06, "ABS_THROTTLE", -1023, 1023, 0, 0, 0), (0x08, "ABS_WHEEL", 0, 1023, 0, 0, 0),
       (0x18, "ABS_PRESSURE", 0, 8191, 0, 0, 0), (0x19, "ABS_DISTANCE", 0, 63, 0, 0, 0),
       (0x1a, "ABS_TILT_X", -64, 63, 0, 0, 57), (0x1b, "ABS_TILT_Y", -64, 63, 0, 0, 57),
       (0x28, "ABS_MISC", 0, 0, 0, 0, 0)]
MSC = {0: "MSC_SERIAL"}


def bitmask_lines(tag, kind, codes, nbytes):
    bits = bytearray(nbytes)
    for c in codes:
        bits[c // 8] |= 1 << (c % 8)
    out = []
    for i in range(0, nbytes, 8):
        out.append("%s: %02x %s" % (tag, kind, " ".join("%02x" % b for b in bits[i:i + 8])) if kind is not None
                   else "%s: %s" % (tag, " ".join("%02x" % b for b in bits[i:i + 8])))
    return out


def description():
    d = ["# EVEMU 1.3", "# Kernel: 6.1.0-28-amd64", "# DMI: dmi:bvnLENOVO:bvrN2HET77W:svnLENOVO:pn20QD:",
         "# Input device name: \"Wacom Intuos Pro M Pen\"",
         "# Input device ID: bus 0x03 vendor 0x56a product 0x357 version 0x110", "# Supported events:",
         "#   Event type 0 (EV_SYN)", "#     Event code 0 (SYN_REPORT)", "#     Event code 1 (SYN_CONFIG)",
         "#     Event code 2 (SYN_MT_REPORT)", "#     Event code 3 (SYN_DROPPED)", "#     Event code 4 ((null))",
         "#   Event type 1 (EV_KEY)"]
    for code in sorted(KEYS):
        d.append("#     Event code %d (%s)" % (code, KEYS[code]))
    d.append("#   Event type 3 (EV_ABS)")
    for code, name, lo, hi, fuzz, flat, res in ABS:
        d += ["#     Event code %d (%s)" % (code, name), "#       Value      0", "#       Min   %6d" % lo,
              "#       Max   %6d" % hi, "#       Fuzz  %6d" % fuzz, "#       Flat  %6d" % flat,
              "#       Resolution %3d" % res]
    d += ["#   Event type 4 (EV_MSC)", "#     Event code 0 (MSC_SERIAL)", "# Properties:",
          "#   Property  type 0 (INPUT_PROP_POINTER)"]
    return d


def capabilities():
    c = ["N: Wacom Intuos Pro M Pen", "I: 0003 056a 0357 0110", "P: 01 00 00 00 00 00 00 00"]
    c += bitmask_lines("B", 0x00, [0, 1, 2, 3, 4], 8)
    c += bitmask_lines("B", 0x01, KEYS.keys(), 96)
    c += bitmask_lines("B", 0x02, [], 8)
    c += bitmask_lines("B", 0x03, [a[0] for a in ABS], 8)
    c += bitmask_lines("B", 0x04, MSC.keys(), 8)
    for kind in (0x05, 0x11, 0x12, 0x14, 0x15):  # switches, LEDs, sounds, autorepeat, force feedback: none
        c += bitmask_lines("B", kind, [], 8)
    for code, _, lo, hi, fuzz, flat, res in ABS:
        c.append("A: %02x %d %d %d %d %d" % (code, lo, hi, fuzz, flat, res))
    c += ["L: 00 0", "S: 00 0"]  # LED and switch states (this pen has neither lit nor set)
    return c


class Events:
    def __init__(self):
        self.lines, self.t, self.last = [], 0.0, 0.0

    def ev(self, kind, code, value, name):
        sec, usec = int(self.t), int(round((self.t - int(self.t)) * 1e6))
        self.lines.append("E: %d.%06d %04x %04x %04d\t# %s" % (sec, usec, kind, code, value, name))

    def frame(self, *events):
        for kind, code, value, name in events:
            self.ev(kind, code, value, name)
        self.ev(0, 0, 0, "------------ SYN_REPORT (0) ---------- +%dms" % round((self.t - self.last) * 1000))
        self.last = self.t
        self.t += 0.005


def events():
    e = Events()
    e.t = e.last = 1.0
    e.frame((4, 0, 0x8000, "EV_MSC / MSC_SERIAL          32768"), (3, 0, 8000, "EV_ABS / ABS_X 8000"),
            (3, 1, 9000, "EV_ABS / ABS_Y 9000"), (3, 0x19, 40, "EV_ABS / ABS_DISTANCE 40"),
            (1, 320, 1, "EV_KEY / BTN_TOOL_PEN 1"))
    for stroke, y in enumerate((9000, 15000)):
        for k in range(41):
            x = 8000 + 600 * k
            pressure = 0 if k in (0, 40) else 2500 + 20 * k
            ev = [(3, 0, x, "EV_ABS / ABS_X %d" % x), (3, 1, y, "EV_ABS / ABS_Y %d" % y),
                  (3, 0x18, pressure, "EV_ABS / ABS_PRESSURE %d" % pressure),
                  (3, 0x1a, 10 + stroke, "EV_ABS / ABS_TILT_X %d" % (10 + stroke)),
                  (3, 0x19, 0 if pressure else 12, "EV_ABS / ABS_DISTANCE %d" % (0 if pressure else 12))]
            if k == 1:
                ev.append((1, 330, 1, "EV_KEY / BTN_TOUCH 1"))
            if k == 40:
                ev.append((1, 330, 0, "EV_KEY / BTN_TOUCH 0"))
            e.frame(*ev)
        e.t += 0.3
    e.frame((3, 0x19, 63, "EV_ABS / ABS_DISTANCE 63"), (1, 320, 0, "EV_KEY / BTN_TOOL_PEN 0"),
            (4, 0, 0x8000, "EV_MSC / MSC_SERIAL          32768"))
    return e.lines


if __name__ == "__main__":
    print("\n".join(description() + capabilities() + events()))
