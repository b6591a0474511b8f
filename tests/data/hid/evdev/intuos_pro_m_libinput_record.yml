# libinput record
version: 1
ndevices: 2
libinput:
  version: "1.22.1"
  git: "unknown"
system:
  os: "debian:12"
  kernel: "6.1.0-28-amd64"
  dmi: "dmi:bvnLENOVO:bvrN2HET77W:svnLENOVO:pn20QD:"
devices:
  - node: /dev/input/event17
    evdev:
        # Name: Wacom Intuos Pro M Pad
        # ID: bus 0x3 vendor 0x56a product 0x357 version 0x110
        # Supported Events:
        # Event type 0 (EV_SYN)
        # Event type 1 (EV_KEY)
        #   Event code 256 (BTN_0)
        #   Event code 257 (BTN_1)
        #   Event code 258 (BTN_2)
        #   Event code 259 (BTN_3)
        #   Event code 331 (BTN_STYLUS)
        # Event type 3 (EV_ABS)
        #   Event code 0 (ABS_X)
        #       Value        0
        #       Min          0
        #       Max          1
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 1 (ABS_Y)
        #       Value        0
        #       Min          0
        #       Max          1
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 8 (ABS_WHEEL)
        #       Value        0
        #       Min          0
        #       Max         71
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 40 (ABS_MISC)
        #       Value        0
        #       Min          0
        #       Max          0
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        # Event type 4 (EV_MSC)
        #   Event code 0 (MSC_SERIAL)
        # Properties:
        name: "Wacom Intuos Pro M Pad"
        id: [3, 1386, 855, 272]
        codes:
          0: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15] # EV_SYN
          1: [256, 257, 258, 259, 331] # EV_KEY
          3: [0, 1, 8, 40] # EV_ABS
          4: [0] # EV_MSC
        absinfo:
          0: [0, 1, 0, 0, 0]
          1: [0, 1, 0, 0, 0]
          8: [0, 71, 0, 0, 0]
          40: [0, 0, 0, 0, 0]
        properties: [0]
    hid: [
      0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x10, 0xc0
    ]
    udev:
      properties:
      - ID_INPUT=1
      - ID_INPUT_TABLET=1
      - ID_INPUT_TABLET_PAD=1
      - LIBINPUT_DEVICE_GROUP=3/56a/357:usb-0000:00:14.0-2
    quirks:
    events:
  - node: /dev/input/event16
    evdev:
        # Name: Wacom Intuos Pro M Pen
        # ID: bus 0x3 vendor 0x56a product 0x357 version 0x110
        # Supported Events:
        # Event type 0 (EV_SYN)
        # Event type 1 (EV_KEY)
        #   Event code 320 (BTN_TOOL_PEN)
        #   Event code 321 (BTN_TOOL_RUBBER)
        #   Event code 322 (BTN_TOOL_BRUSH)
        #   Event code 323 (BTN_TOOL_PENCIL)
        #   Event code 324 (BTN_TOOL_AIRBRUSH)
        #   Event code 326 (BTN_TOOL_MOUSE)
        #   Event code 327 (BTN_TOOL_LENS)
        #   Event code 329 (BTN_STYLUS3)
        #   Event code 330 (BTN_TOUCH)
        #   Event code 331 (BTN_STYLUS)
        #   Event code 332 (BTN_STYLUS2)
        # Event type 3 (EV_ABS)
        #   Event code 0 (ABS_X)
        #       Value        0
        #       Min          0
        #       Max      44800
        #       Fuzz         4
        #       Flat         0
        #       Resolution 200
        #   Event code 1 (ABS_Y)
        #       Value        0
        #       Min          0
        #       Max      29600
        #       Fuzz         4
        #       Flat         0
        #       Resolution 200
        #   Event code 2 (ABS_Z)
        #       Value        0
        #       Min       -900
        #       Max        899
        #       Fuzz         0
        #       Flat         0
        #       Resolution 287
        #   Event code 5 (ABS_RZ)
        #       Value        0
        #       Min       -900
        #       Max        899
        #       Fuzz         0
        #       Flat         0
        #       Resolution 287
        #   Event code 6 (ABS_THROTTLE)
        #       Value        0
        #       Min      -1023
        #       Max       1023
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 8 (ABS_WHEEL)
        #       Value        0
        #       Min          0
        #       Max       1023
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 24 (ABS_PRESSURE)
        #       Value        0
        #       Min          0
        #       Max       8191
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 25 (ABS_DISTANCE)
        #       Value        0
        #       Min          0
        #       Max         63
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        #   Event code 26 (ABS_TILT_X)
        #       Value        0
        #       Min        -64
        #       Max         63
        #       Fuzz         0
        #       Flat         0
        #       Resolution  57
        #   Event code 27 (ABS_TILT_Y)
        #       Value        0
        #       Min        -64
        #       Max         63
        #       Fuzz         0
        #       Flat         0
        #       Resolution  57
        #   Event code 40 (ABS_MISC)
        #       Value        0
        #       Min          0
        #       Max          0
        #       Fuzz         0
        #       Flat         0
        #       Resolution   0
        # Event type 4 (EV_MSC)
        #   Event code 0 (MSC_SERIAL)
        # Properties:
        name: "Wacom Intuos Pro M Pen"
        id: [3, 1386, 855, 272]
        codes:
          0: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15] # EV_SYN
          1: [320, 321, 322, 323, 324, 326, 327, 329, 330, 331, 332] # EV_KEY
          3: [0, 1, 2, 5, 6, 8, 24, 25, 26, 27, 40] # EV_ABS
          4: [0] # EV_MSC
        absinfo:
          0: [0, 44800, 4, 0, 200]
          1: [0, 29600, 4, 0, 200]
          2: [-900, 899, 0, 0, 287]
          5: [-900, 899, 0, 0, 287]
          6: [-1023, 1023, 0, 0, 0]
          8: [0, 1023, 0, 0, 0]
          24: [0, 8191, 0, 0, 0]
          25: [0, 63, 0, 0, 0]
          26: [-64, 63, 0, 0, 57]
          27: [-64, 63, 0, 0, 57]
          40: [0, 0, 0, 0, 0]
        properties: [0]
    hid: [
      0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x10, 0xc0
    ]
    udev:
      properties:
      - ID_INPUT=1
      - ID_INPUT_TABLET=1
      - LIBINPUT_DEVICE_GROUP=3/56a/357:usb-0000:00:14.0-2
    quirks:
    events:
    # Current time is 14:02:11
    - evdev:
      - [  0,      0,   4,   0,   32768] # EV_MSC / MSC_SERIAL          32768
      - [  0,      0,   3,   0,    8000] # EV_ABS / ABS_X 8000
      - [  0,      0,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,      0,   3,  25,      40] # EV_ABS / ABS_DISTANCE 40
      - [  0,      0,   1, 320,       1] # EV_KEY / BTN_TOOL_PEN 1
      - [  0,      0,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +0ms
    - evdev:
      - [  0,   5000,   3,   0,    8000] # EV_ABS / ABS_X 8000
      - [  0,   5000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,   5000,   3,  24,       0] # EV_ABS / ABS_PRESSURE 0
      - [  0,   5000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,   5000,   3,  25,      12] # EV_ABS / ABS_DISTANCE 12
      - [  0,   5000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - libinput:
      - {time: 0.005000, type: TABLET_TOOL_PROXIMITY, proximity: in, axes: "xy", tool: "pen"}
    - evdev:
      - [  0,  10000,   3,   0,    8600] # EV_ABS / ABS_X 8600
      - [  0,  10000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  10000,   3,  24,    2520] # EV_ABS / ABS_PRESSURE 2520
      - [  0,  10000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  10000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  10000,   1, 330,       1] # EV_KEY / BTN_TOUCH 1
      - [  0,  10000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  15000,   3,   0,    9200] # EV_ABS / ABS_X 9200
      - [  0,  15000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  15000,   3,  24,    2540] # EV_ABS / ABS_PRESSURE 2540
      - [  0,  15000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  15000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  15000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  20000,   3,   0,    9800] # EV_ABS / ABS_X 9800
      - [  0,  20000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  20000,   3,  24,    2560] # EV_ABS / ABS_PRESSURE 2560
      - [  0,  20000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  20000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  20000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  25000,   3,   0,   10400] # EV_ABS / ABS_X 10400
      - [  0,  25000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  25000,   3,  24,    2580] # EV_ABS / ABS_PRESSURE 2580
      - [  0,  25000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  25000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  25000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  30000,   3,   0,   11000] # EV_ABS / ABS_X 11000
      - [  0,  30000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  30000,   3,  24,    2600] # EV_ABS / ABS_PRESSURE 2600
      - [  0,  30000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  30000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  30000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  35000,   3,   0,   11600] # EV_ABS / ABS_X 11600
      - [  0,  35000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  35000,   3,  24,    2620] # EV_ABS / ABS_PRESSURE 2620
      - [  0,  35000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  35000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  35000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  40000,   3,   0,   12200] # EV_ABS / ABS_X 12200
      - [  0,  40000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  40000,   3,  24,    2640] # EV_ABS / ABS_PRESSURE 2640
      - [  0,  40000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  40000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  40000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  45000,   3,   0,   12800] # EV_ABS / ABS_X 12800
      - [  0,  45000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  45000,   3,  24,    2660] # EV_ABS / ABS_PRESSURE 2660
      - [  0,  45000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  45000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  45000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  50000,   3,   0,   13400] # EV_ABS / ABS_X 13400
      - [  0,  50000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  50000,   3,  24,    2680] # EV_ABS / ABS_PRESSURE 2680
      - [  0,  50000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  50000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  50000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  55000,   3,   0,   14000] # EV_ABS / ABS_X 14000
      - [  0,  55000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  55000,   3,  24,    2700] # EV_ABS / ABS_PRESSURE 2700
      - [  0,  55000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  55000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  55000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  60000,   3,   0,   14600] # EV_ABS / ABS_X 14600
      - [  0,  60000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  60000,   3,  24,    2720] # EV_ABS / ABS_PRESSURE 2720
      - [  0,  60000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  60000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  60000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  65000,   3,   0,   15200] # EV_ABS / ABS_X 15200
      - [  0,  65000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  65000,   3,  24,    2740] # EV_ABS / ABS_PRESSURE 2740
      - [  0,  65000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  65000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  65000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  70000,   3,   0,   15800] # EV_ABS / ABS_X 15800
      - [  0,  70000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  70000,   3,  24,    2760] # EV_ABS / ABS_PRESSURE 2760
      - [  0,  70000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  70000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  70000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  75000,   3,   0,   16400] # EV_ABS / ABS_X 16400
      - [  0,  75000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  75000,   3,  24,    2780] # EV_ABS / ABS_PRESSURE 2780
      - [  0,  75000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  75000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  75000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  80000,   3,   0,   17000] # EV_ABS / ABS_X 17000
      - [  0,  80000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  80000,   3,  24,    2800] # EV_ABS / ABS_PRESSURE 2800
      - [  0,  80000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  80000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  80000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  85000,   3,   0,   17600] # EV_ABS / ABS_X 17600
      - [  0,  85000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  85000,   3,  24,    2820] # EV_ABS / ABS_PRESSURE 2820
      - [  0,  85000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  85000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  85000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  90000,   3,   0,   18200] # EV_ABS / ABS_X 18200
      - [  0,  90000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  90000,   3,  24,    2840] # EV_ABS / ABS_PRESSURE 2840
      - [  0,  90000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  90000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  90000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0,  95000,   3,   0,   18800] # EV_ABS / ABS_X 18800
      - [  0,  95000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0,  95000,   3,  24,    2860] # EV_ABS / ABS_PRESSURE 2860
      - [  0,  95000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0,  95000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0,  95000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 100000,   3,   0,   19400] # EV_ABS / ABS_X 19400
      - [  0, 100000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 100000,   3,  24,    2880] # EV_ABS / ABS_PRESSURE 2880
      - [  0, 100000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 100000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 100000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 105000,   3,   0,   20000] # EV_ABS / ABS_X 20000
      - [  0, 105000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 105000,   3,  24,    2900] # EV_ABS / ABS_PRESSURE 2900
      - [  0, 105000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 105000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 105000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 110000,   3,   0,   20600] # EV_ABS / ABS_X 20600
      - [  0, 110000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 110000,   3,  24,    2920] # EV_ABS / ABS_PRESSURE 2920
      - [  0, 110000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 110000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 110000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 115000,   3,   0,   21200] # EV_ABS / ABS_X 21200
      - [  0, 115000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 115000,   3,  24,    2940] # EV_ABS / ABS_PRESSURE 2940
      - [  0, 115000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 115000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 115000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 120000,   3,   0,   21800] # EV_ABS / ABS_X 21800
      - [  0, 120000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 120000,   3,  24,    2960] # EV_ABS / ABS_PRESSURE 2960
      - [  0, 120000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 120000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 120000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 125000,   3,   0,   22400] # EV_ABS / ABS_X 22400
      - [  0, 125000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 125000,   3,  24,    2980] # EV_ABS / ABS_PRESSURE 2980
      - [  0, 125000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 125000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 125000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 130000,   3,   0,   23000] # EV_ABS / ABS_X 23000
      - [  0, 130000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 130000,   3,  24,    3000] # EV_ABS / ABS_PRESSURE 3000
      - [  0, 130000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 130000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 130000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 135000,   3,   0,   23600] # EV_ABS / ABS_X 23600
      - [  0, 135000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 135000,   3,  24,    3020] # EV_ABS / ABS_PRESSURE 3020
      - [  0, 135000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 135000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 135000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 140000,   3,   0,   24200] # EV_ABS / ABS_X 24200
      - [  0, 140000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 140000,   3,  24,    3040] # EV_ABS / ABS_PRESSURE 3040
      - [  0, 140000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 140000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 140000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 145000,   3,   0,   24800] # EV_ABS / ABS_X 24800
      - [  0, 145000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 145000,   3,  24,    3060] # EV_ABS / ABS_PRESSURE 3060
      - [  0, 145000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 145000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 145000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 150000,   3,   0,   25400] # EV_ABS / ABS_X 25400
      - [  0, 150000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 150000,   3,  24,    3080] # EV_ABS / ABS_PRESSURE 3080
      - [  0, 150000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 150000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 150000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 155000,   3,   0,   26000] # EV_ABS / ABS_X 26000
      - [  0, 155000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 155000,   3,  24,    3100] # EV_ABS / ABS_PRESSURE 3100
      - [  0, 155000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 155000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 155000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 160000,   3,   0,   26600] # EV_ABS / ABS_X 26600
      - [  0, 160000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 160000,   3,  24,    3120] # EV_ABS / ABS_PRESSURE 3120
      - [  0, 160000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 160000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 160000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 165000,   3,   0,   27200] # EV_ABS / ABS_X 27200
      - [  0, 165000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 165000,   3,  24,    3140] # EV_ABS / ABS_PRESSURE 3140
      - [  0, 165000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 165000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 165000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 170000,   3,   0,   27800] # EV_ABS / ABS_X 27800
      - [  0, 170000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 170000,   3,  24,    3160] # EV_ABS / ABS_PRESSURE 3160
      - [  0, 170000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 170000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 170000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 175000,   3,   0,   28400] # EV_ABS / ABS_X 28400
      - [  0, 175000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 175000,   3,  24,    3180] # EV_ABS / ABS_PRESSURE 3180
      - [  0, 175000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 175000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 175000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 180000,   3,   0,   29000] # EV_ABS / ABS_X 29000
      - [  0, 180000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 180000,   3,  24,    3200] # EV_ABS / ABS_PRESSURE 3200
      - [  0, 180000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 180000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 180000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 185000,   3,   0,   29600] # EV_ABS / ABS_X 29600
      - [  0, 185000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 185000,   3,  24,    3220] # EV_ABS / ABS_PRESSURE 3220
      - [  0, 185000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 185000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 185000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 190000,   3,   0,   30200] # EV_ABS / ABS_X 30200
      - [  0, 190000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 190000,   3,  24,    3240] # EV_ABS / ABS_PRESSURE 3240
      - [  0, 190000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 190000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 190000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 195000,   3,   0,   30800] # EV_ABS / ABS_X 30800
      - [  0, 195000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 195000,   3,  24,    3260] # EV_ABS / ABS_PRESSURE 3260
      - [  0, 195000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 195000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 195000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 200000,   3,   0,   31400] # EV_ABS / ABS_X 31400
      - [  0, 200000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 200000,   3,  24,    3280] # EV_ABS / ABS_PRESSURE 3280
      - [  0, 200000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 200000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 200000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 205000,   3,   0,   32000] # EV_ABS / ABS_X 32000
      - [  0, 205000,   3,   1,    9000] # EV_ABS / ABS_Y 9000
      - [  0, 205000,   3,  24,       0] # EV_ABS / ABS_PRESSURE 0
      - [  0, 205000,   3,  26,      10] # EV_ABS / ABS_TILT_X 10
      - [  0, 205000,   3,  25,      12] # EV_ABS / ABS_DISTANCE 12
      - [  0, 205000,   1, 330,       0] # EV_KEY / BTN_TOUCH 0
      - [  0, 205000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 510000,   3,   0,    8000] # EV_ABS / ABS_X 8000
      - [  0, 510000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 510000,   3,  24,       0] # EV_ABS / ABS_PRESSURE 0
      - [  0, 510000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 510000,   3,  25,      12] # EV_ABS / ABS_DISTANCE 12
      - [  0, 510000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +305ms
    - evdev:
      - [  0, 515000,   3,   0,    8600] # EV_ABS / ABS_X 8600
      - [  0, 515000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 515000,   3,  24,    2520] # EV_ABS / ABS_PRESSURE 2520
      - [  0, 515000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 515000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 515000,   1, 330,       1] # EV_KEY / BTN_TOUCH 1
      - [  0, 515000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 520000,   3,   0,    9200] # EV_ABS / ABS_X 9200
      - [  0, 520000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 520000,   3,  24,    2540] # EV_ABS / ABS_PRESSURE 2540
      - [  0, 520000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 520000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 520000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 525000,   3,   0,    9800] # EV_ABS / ABS_X 9800
      - [  0, 525000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 525000,   3,  24,    2560] # EV_ABS / ABS_PRESSURE 2560
      - [  0, 525000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 525000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 525000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 530000,   3,   0,   10400] # EV_ABS / ABS_X 10400
      - [  0, 530000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 530000,   3,  24,    2580] # EV_ABS / ABS_PRESSURE 2580
      - [  0, 530000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 530000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 530000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 535000,   3,   0,   11000] # EV_ABS / ABS_X 11000
      - [  0, 535000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 535000,   3,  24,    2600] # EV_ABS / ABS_PRESSURE 2600
      - [  0, 535000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 535000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 535000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 540000,   3,   0,   11600] # EV_ABS / ABS_X 11600
      - [  0, 540000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 540000,   3,  24,    2620] # EV_ABS / ABS_PRESSURE 2620
      - [  0, 540000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 540000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 540000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 545000,   3,   0,   12200] # EV_ABS / ABS_X 12200
      - [  0, 545000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 545000,   3,  24,    2640] # EV_ABS / ABS_PRESSURE 2640
      - [  0, 545000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 545000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 545000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 550000,   3,   0,   12800] # EV_ABS / ABS_X 12800
      - [  0, 550000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 550000,   3,  24,    2660] # EV_ABS / ABS_PRESSURE 2660
      - [  0, 550000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 550000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 550000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 555000,   3,   0,   13400] # EV_ABS / ABS_X 13400
      - [  0, 555000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 555000,   3,  24,    2680] # EV_ABS / ABS_PRESSURE 2680
      - [  0, 555000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 555000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 555000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 560000,   3,   0,   14000] # EV_ABS / ABS_X 14000
      - [  0, 560000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 560000,   3,  24,    2700] # EV_ABS / ABS_PRESSURE 2700
      - [  0, 560000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 560000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 560000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 565000,   3,   0,   14600] # EV_ABS / ABS_X 14600
      - [  0, 565000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 565000,   3,  24,    2720] # EV_ABS / ABS_PRESSURE 2720
      - [  0, 565000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 565000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 565000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 570000,   3,   0,   15200] # EV_ABS / ABS_X 15200
      - [  0, 570000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 570000,   3,  24,    2740] # EV_ABS / ABS_PRESSURE 2740
      - [  0, 570000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 570000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 570000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 575000,   3,   0,   15800] # EV_ABS / ABS_X 15800
      - [  0, 575000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 575000,   3,  24,    2760] # EV_ABS / ABS_PRESSURE 2760
      - [  0, 575000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 575000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 575000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 580000,   3,   0,   16400] # EV_ABS / ABS_X 16400
      - [  0, 580000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 580000,   3,  24,    2780] # EV_ABS / ABS_PRESSURE 2780
      - [  0, 580000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 580000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 580000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 585000,   3,   0,   17000] # EV_ABS / ABS_X 17000
      - [  0, 585000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 585000,   3,  24,    2800] # EV_ABS / ABS_PRESSURE 2800
      - [  0, 585000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 585000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 585000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 590000,   3,   0,   17600] # EV_ABS / ABS_X 17600
      - [  0, 590000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 590000,   3,  24,    2820] # EV_ABS / ABS_PRESSURE 2820
      - [  0, 590000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 590000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 590000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 595000,   3,   0,   18200] # EV_ABS / ABS_X 18200
      - [  0, 595000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 595000,   3,  24,    2840] # EV_ABS / ABS_PRESSURE 2840
      - [  0, 595000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 595000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 595000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 600000,   3,   0,   18800] # EV_ABS / ABS_X 18800
      - [  0, 600000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 600000,   3,  24,    2860] # EV_ABS / ABS_PRESSURE 2860
      - [  0, 600000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 600000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 600000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 605000,   3,   0,   19400] # EV_ABS / ABS_X 19400
      - [  0, 605000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 605000,   3,  24,    2880] # EV_ABS / ABS_PRESSURE 2880
      - [  0, 605000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 605000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 605000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 610000,   3,   0,   20000] # EV_ABS / ABS_X 20000
      - [  0, 610000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 610000,   3,  24,    2900] # EV_ABS / ABS_PRESSURE 2900
      - [  0, 610000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 610000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 610000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 615000,   3,   0,   20600] # EV_ABS / ABS_X 20600
      - [  0, 615000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 615000,   3,  24,    2920] # EV_ABS / ABS_PRESSURE 2920
      - [  0, 615000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 615000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 615000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 620000,   3,   0,   21200] # EV_ABS / ABS_X 21200
      - [  0, 620000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 620000,   3,  24,    2940] # EV_ABS / ABS_PRESSURE 2940
      - [  0, 620000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 620000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 620000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 625000,   3,   0,   21800] # EV_ABS / ABS_X 21800
      - [  0, 625000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 625000,   3,  24,    2960] # EV_ABS / ABS_PRESSURE 2960
      - [  0, 625000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 625000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 625000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 630000,   3,   0,   22400] # EV_ABS / ABS_X 22400
      - [  0, 630000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 630000,   3,  24,    2980] # EV_ABS / ABS_PRESSURE 2980
      - [  0, 630000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 630000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 630000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 635000,   3,   0,   23000] # EV_ABS / ABS_X 23000
      - [  0, 635000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 635000,   3,  24,    3000] # EV_ABS / ABS_PRESSURE 3000
      - [  0, 635000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 635000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 635000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 640000,   3,   0,   23600] # EV_ABS / ABS_X 23600
      - [  0, 640000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 640000,   3,  24,    3020] # EV_ABS / ABS_PRESSURE 3020
      - [  0, 640000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 640000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 640000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 645000,   3,   0,   24200] # EV_ABS / ABS_X 24200
      - [  0, 645000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 645000,   3,  24,    3040] # EV_ABS / ABS_PRESSURE 3040
      - [  0, 645000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 645000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 645000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 650000,   3,   0,   24800] # EV_ABS / ABS_X 24800
      - [  0, 650000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 650000,   3,  24,    3060] # EV_ABS / ABS_PRESSURE 3060
      - [  0, 650000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 650000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 650000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 655000,   3,   0,   25400] # EV_ABS / ABS_X 25400
      - [  0, 655000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 655000,   3,  24,    3080] # EV_ABS / ABS_PRESSURE 3080
      - [  0, 655000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 655000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 655000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 660000,   3,   0,   26000] # EV_ABS / ABS_X 26000
      - [  0, 660000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 660000,   3,  24,    3100] # EV_ABS / ABS_PRESSURE 3100
      - [  0, 660000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 660000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 660000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 665000,   3,   0,   26600] # EV_ABS / ABS_X 26600
      - [  0, 665000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 665000,   3,  24,    3120] # EV_ABS / ABS_PRESSURE 3120
      - [  0, 665000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 665000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 665000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 670000,   3,   0,   27200] # EV_ABS / ABS_X 27200
      - [  0, 670000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 670000,   3,  24,    3140] # EV_ABS / ABS_PRESSURE 3140
      - [  0, 670000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 670000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 670000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 675000,   3,   0,   27800] # EV_ABS / ABS_X 27800
      - [  0, 675000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 675000,   3,  24,    3160] # EV_ABS / ABS_PRESSURE 3160
      - [  0, 675000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 675000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 675000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 680000,   3,   0,   28400] # EV_ABS / ABS_X 28400
      - [  0, 680000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 680000,   3,  24,    3180] # EV_ABS / ABS_PRESSURE 3180
      - [  0, 680000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 680000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 680000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 685000,   3,   0,   29000] # EV_ABS / ABS_X 29000
      - [  0, 685000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 685000,   3,  24,    3200] # EV_ABS / ABS_PRESSURE 3200
      - [  0, 685000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 685000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 685000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 690000,   3,   0,   29600] # EV_ABS / ABS_X 29600
      - [  0, 690000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 690000,   3,  24,    3220] # EV_ABS / ABS_PRESSURE 3220
      - [  0, 690000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 690000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 690000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 695000,   3,   0,   30200] # EV_ABS / ABS_X 30200
      - [  0, 695000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 695000,   3,  24,    3240] # EV_ABS / ABS_PRESSURE 3240
      - [  0, 695000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 695000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 695000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 700000,   3,   0,   30800] # EV_ABS / ABS_X 30800
      - [  0, 700000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 700000,   3,  24,    3260] # EV_ABS / ABS_PRESSURE 3260
      - [  0, 700000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 700000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 700000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 705000,   3,   0,   31400] # EV_ABS / ABS_X 31400
      - [  0, 705000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 705000,   3,  24,    3280] # EV_ABS / ABS_PRESSURE 3280
      - [  0, 705000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 705000,   3,  25,       0] # EV_ABS / ABS_DISTANCE 0
      - [  0, 705000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  0, 710000,   3,   0,   32000] # EV_ABS / ABS_X 32000
      - [  0, 710000,   3,   1,   15000] # EV_ABS / ABS_Y 15000
      - [  0, 710000,   3,  24,       0] # EV_ABS / ABS_PRESSURE 0
      - [  0, 710000,   3,  26,      11] # EV_ABS / ABS_TILT_X 11
      - [  0, 710000,   3,  25,      12] # EV_ABS / ABS_DISTANCE 12
      - [  0, 710000,   1, 330,       0] # EV_KEY / BTN_TOUCH 0
      - [  0, 710000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +5ms
    - evdev:
      - [  1,  15000,   3,  25,      63] # EV_ABS / ABS_DISTANCE 63
      - [  1,  15000,   1, 320,       0] # EV_KEY / BTN_TOOL_PEN 0
      - [  1,  15000,   4,   0,   32768] # EV_MSC / MSC_SERIAL          32768
      - [  1,  15000,   0,   0,       0] # ------------ SYN_REPORT (0) ---------- +305ms
    # Current time is 14:02:12
