"""A PNG of a batch's HTML comparison report (the screenshot of docs/batch.md), rendered offscreen by QtWebKit.

    QT_QPA_PLATFORM=offscreen .venv/bin/python bench/batch_report_screenshot.py REPORT.html OUT.png [--width 900]

REPORT.html: written by ``python -m pednav.core.batch ... --report REPORT.html`` or pednav:batchreplay's
OUTPUT_REPORT (its figures are embedded, so the page needs nothing else).  The whole page is rendered at
``--width`` CSS pixels, as tall as its content.
"""

import argparse
import os
import sys
from pathlib import Path


def render(html_path, png_path, width=900):
    """Render ``html_path`` to ``png_path``; returns the image size (width, height)."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from PyQt5.QtCore import QEventLoop, QSize, QUrl
    from PyQt5.QtGui import QImage, QPainter
    from PyQt5.QtWebKitWidgets import QWebPage
    from PyQt5.QtWidgets import QApplication

    app = QApplication.instance() or QApplication(sys.argv[:1])
    page = QWebPage()
    loop = QEventLoop()
    page.mainFrame().loadFinished.connect(loop.quit)
    page.setViewportSize(QSize(width, 600))
    page.mainFrame().setHtml(Path(html_path).read_text(encoding="utf-8"), QUrl.fromLocalFile(str(html_path)))
    loop.exec_()
    size = page.mainFrame().contentsSize()
    page.setViewportSize(QSize(width, size.height()))
    image = QImage(page.viewportSize(), QImage.Format_ARGB32)
    image.fill(0xFFFFFFFF)
    painter = QPainter(image)
    page.mainFrame().render(painter)
    painter.end()
    if not image.save(str(png_path)):
        raise SystemExit(f"could not write {png_path}")
    del app
    return image.width(), image.height()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report", type=Path)
    ap.add_argument("png", type=Path)
    ap.add_argument("--width", type=int, default=900)
    args = ap.parse_args()
    w, h = render(args.report, args.png, args.width)
    print(f"{args.png}: {w} × {h} px")


if __name__ == "__main__":
    main()
