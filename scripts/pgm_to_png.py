#!/usr/bin/env python3
"""pgm_to_png.py IN.pgm OUT.png [max_side]: 8-bit PGM (P5) to grayscale PNG,
shrunk by an integer factor (minimum of each block, so walls survive) until
the longer side is at most max_side (default 800). Standard library only."""
import struct
import sys
import zlib


def read_pgm(path):
    data = open(path, 'rb').read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            pos = data.index(b'\n', pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1:pos + 1 + w * h]


def main():
    w, h, pixels = read_pgm(sys.argv[1])
    max_side = int(sys.argv[3]) if len(sys.argv) > 3 else 800
    f = max(1, -(-max(w, h) // max_side))
    ow, oh = w // f, h // f
    rows = []
    for y in range(oh):
        row = bytearray(ow)
        for x in range(ow):
            row[x] = min(pixels[(y * f + dy) * w + x * f + dx] for dy in range(f) for dx in range(f))
        rows.append(b'\x00' + bytes(row))

    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)

    png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', ow, oh, 8, 0, 0, 0, 0))
    png += chunk(b'IDAT', zlib.compress(b''.join(rows), 9)) + chunk(b'IEND', b'')
    open(sys.argv[2], 'wb').write(png)


if __name__ == '__main__':
    main()
