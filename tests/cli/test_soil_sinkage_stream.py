#!/usr/bin/python3
"""soil-sinkage --from - answers each input row before the next one is written (a co-simulation
that varies the soil row by row), and gives the same rows as the whole input sent in one piece.

Usage: test_soil_sinkage_stream.py --bin-dir DIR --source-dir SRC

The filter flushes when its input runs dry (CsvReader::on_wait), not per row: a tool that held
its answers until a buffer filled, or until the end of the input, times out here (5 s a row).
"""
import argparse
import os
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from line_reader import read_line  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin-dir", required=True)
    parser.add_argument("--source-dir", required=True)
    options = parser.parse_args()
    args = [os.path.join(options.bin_dir, "soil-sinkage"), "--soil",
            os.path.join(options.source_dir, "soils/fertile-loam.json"), "--tractor",
            os.path.join(options.source_dir, "tractors/t6-180.json"), "--from", "-"]
    env = dict(os.environ, LC_ALL="C")
    rows_in = ["13000,1.01", "14000,0.7", "15000,0.11", "27000,1.3"]
    failed = 0
    process = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               env=env, bufsize=0)
    process.stdin.write(b"wheel_load_N,n\n")
    answers = []
    for index, row in enumerate(rows_in):
        process.stdin.write((row + "\n").encode())
        if index == 0:  # the header goes out with the first valid row, not before
            header = read_line(process.stdout)
            ok = header is not None and header.startswith("wheel_load_N,theta_s_rad")
            print("ok" if ok else "FAIL", "header arrives with the first row's answer", "" if ok else repr(header))
            failed += not ok
        answer = read_line(process.stdout)
        ok = answer is not None and answer.startswith("%.6f," % float(row.split(",")[0]))
        print("ok" if ok else "FAIL", "answer to %s arrives before the next row is written" % row,
              "" if ok else repr(answer))
        failed += not ok
        if answer is None:
            break
        answers.append(answer)
    process.stdin.close()
    code = process.wait(timeout=10)
    whole = subprocess.run(args, input=("wheel_load_N,n\n" + "\n".join(rows_in) + "\n").encode(), capture_output=True,
                           env=env, timeout=10)
    ok = code == 0 and whole.stdout.decode().splitlines(keepends=True)[1:] == answers
    print("ok" if ok else "FAIL", "the same rows as the input sent in one piece")
    failed += not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
