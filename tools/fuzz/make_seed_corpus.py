#!/usr/bin/env python3
"""Writes the checked-in seed corpora of fuzz/corpus/<target>/ that are plain bytes or text
(recordings, pose reports, URIs, configs, MJPEG cut-offs). The database, garment and colour
model seeds come from the chromocap CLI and deploy/ (tools/fuzz/make-seed-corpus.sh calls this
script, then those). Deterministic: re-running it rewrites the same files."""
import os
import struct
import sys
import zlib


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def recording(width, height, frames, codec):
    """A .ccrec as platform/capture/recording_format.h lays it out."""
    settings = b'{"source":"seed"}'
    out = bytearray(b"CCREC\r\n\x1a" + struct.pack("<IIIIII", 1, width, height, codec, len(settings), 0))
    out += settings
    offsets = []
    for i in range(frames):
        raw = bytes(((x * 7 + i * 31) & 0xFF) for x in range(width * height * 3))
        payload = zlib.compress(raw) if codec == 1 else raw
        offsets.append(len(out))
        out += b"FRAM" + struct.pack("<IQQII", len(payload), 100 + i, 5_000_000_000 + i * 33_333_333,
                                     zlib.crc32(payload), 0)
        out += payload
    index_offset = len(out)
    index = b"".join(struct.pack("<Q", o) for o in offsets)
    out += b"INDX" + struct.pack("<I", 0) + index
    out += struct.pack("<QQII", index_offset, frames, zlib.crc32(index), 0) + b"CCRECEND"
    return bytes(out)


def pose_report(found, sequence, version=1, report_id=3):
    dofs = [((k * 977) % 4000) - 2000 for k in range(26)] if found else [0] * 26
    joints = [((k * 131) % 6000) - 3000 for k in range(63)] if found else [0] * 63
    head = struct.pack("<BBBBIIQHH", report_id, version, 1 if found else 0, 0, sequence, 1234 + sequence,
                       5_000_000_000, 50000 if found else 0, 0)
    return head + struct.pack("<26h", *dofs) + struct.pack("<63h", *joints)


def main(corpus):
    c = lambda target, name: os.path.join(corpus, target, name)
    write(c("recording", "raw-2x4x3"), recording(4, 3, 2, 0))
    write(c("recording", "deflate-3x8x8"), recording(8, 8, 3, 1))
    write(c("recording", "empty-16x16"), recording(16, 16, 0, 0))
    write(c("pose_report", "found"), pose_report(True, 7))
    write(c("pose_report", "lost"), pose_report(False, 8))
    write(c("pose_report", "version-2"), pose_report(True, 9, version=2))
    write(c("pose_report", "gamepad-id"), pose_report(True, 9, report_id=1))
    write(c("pose_report", "short"), pose_report(True, 10)[:100])
    for i, uri in enumerate(["v4l2:/dev/video0?width=640&height=480&fps=30&format=mjpeg&exposure=100&gain=40",
                             "libcamera:0", "folder:/data/frames?fps=30&loop=1", "video:/data/take1.mp4",
                             "recording:/data/s.ccrec", "v4l2:/dev/video2?reconnect=1&wb=4500&red_gain=1.5",
                             "can:vcan0?fd=1&base=0x300&rate=50", "hid:?keyboard=1", "json:-",
                             "uinput:?x=1", "v4l2:?width=&=3&fps=30&fps=31"]):
        write(c("uri", "uri-%02d" % i), uri)
    write(c("appliance_config", "duplicate-key.conf"), "frames = 3\n# again\nframes = 4\n")
    write(c("appliance_config", "every-key.conf"),
          "database = /var/lib/chromocap/default.chromodb\ngarment = /usr/share/chromocap/glove20.garment\n"
          "colours = /etc/chromocap/colours.txt\nsource = v4l2:/dev/video0?format=mjpeg\nsink = hid:\n"
          "sink = can:vcan0\nsequence = medley\nframes = 0\nneighbours = 10\nlookup = hamming\n"
          "rerank = 100\nstrip = out.png\n")




def crc32c(data):
    """CRC-32C (Castagnoli), as core/src/database/checksum.cpp computes it."""
    crc = 0xFFFFFFFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = (crc >> 1) ^ (0x82F63B78 if crc & 1 else 0)
    return crc ^ 0xFFFFFFFF


def patched_database(db, field_offset, fmt, value):
    """`db` with one metadata field replaced and both checksums resealed, so the reader gets
    past the CRCs to the range checks (database_format.h: header 64 bytes, 32-byte directory
    entries id/elemsize/offset/size/crc; the metadata section is found by its id)."""
    b = bytearray(db)
    count = struct.unpack_from("<I", b, 24)[0]
    for k in range(count):
        at = 64 + 32 * k
        sid, _, off, size, _ = struct.unpack_from("<IIQQI", b, at)
        if sid == METADATA_SECTION_ID:
            struct.pack_into(fmt, b, off + field_offset, value)
            struct.pack_into("<I", b, at + 24, crc32c(b[off:off + size]))
            break
    else:
        raise SystemExit("no metadata section")
    header = 64 + 32 * count
    struct.pack_into("<I", b, 32, 0)
    struct.pack_into("<I", b, 32, crc32c(b[:header]))
    return bytes(b)


METADATA_SECTION_ID = 1
HAND_LENGTH, REFERENCE_DEPTH, FX = 12, 16, 24  # offsets in the metadata (database_format.h, meta)


def database_regressions(db_path, corpus):
    """The inputs behind issue 10 point 9's metadata findings: CRC-valid files with a NaN hand
    length, an infinite reference depth, a negative focal length."""
    db = open(db_path, "rb").read()
    out = os.path.join(corpus, "database")
    write(os.path.join(out, "regression-nan-hand-length.chromodb"),
          patched_database(db, HAND_LENGTH, "<f", float("nan")))
    write(os.path.join(out, "regression-inf-reference-depth.chromodb"),
          patched_database(db, REFERENCE_DEPTH, "<f", float("inf")))
    write(os.path.join(out, "regression-negative-fx.chromodb"), patched_database(db, FX, "<d", -600.0))


if __name__ == "__main__":
    # make_seed_corpus.py CORPUS [DATABASE]: the plain seeds; with DATABASE, also the
    # metadata regression inputs patched from it.
    corpus_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..", "fuzz", "corpus")
    main(corpus_dir)
    if len(sys.argv) > 2:
        database_regressions(sys.argv[2], corpus_dir)
