"""``cdpr-design report``: a self-contained HTML (or PDF) report of a study's results folder."""

from __future__ import annotations

__all__ = ["add_arguments", "run"]


def add_arguments(p) -> None:
    p.add_argument("results", metavar="DIR", help="a study's results folder")
    p.add_argument(
        "--out", metavar="FILE.html", help="report file to write (default: DIR/report.html)"
    )
    p.add_argument(
        "--pdf",
        action="store_true",
        help="also print the report to FILE.pdf with headless Chromium",
    )
    p.add_argument(
        "--storage",
        metavar="URL",
        help="the study's RDB storage (optimise --storage), if not the folder's journal",
    )
    p.add_argument(
        "--seeds",
        nargs="+",
        metavar="DIR",
        default=[],
        help="results folders of the same study under other seeds (optimise --seed): the best "
        "volume per cable count is shown per run, with its median and range",
    )


def run(args) -> int:
    from ..report.html import write_report

    written = write_report(
        args.results, args.out, pdf=args.pdf, storage=args.storage, seeds=args.seeds
    )
    for path in written:
        print(f"report written to {path}")
    return 0
