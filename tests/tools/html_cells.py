"""An HTML page's table cells and tags, for the tests of polarcad's HTML summaries (loads nothing, runs no script)."""

from __future__ import annotations

from html.parser import HTMLParser


class HtmlCells(HTMLParser):
    """The text of every ``td``/``th`` cell (``cells``, in order) and every tag seen (``tags``)."""

    def __init__(self) -> None:
        super().__init__()
        self.cells: list[str] = []
        self.tags: set[str] = set()
        self.inside = False

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.add(tag)
        self.inside = tag in ("td", "th")

    def handle_endtag(self, tag: str) -> None:
        self.inside = False

    def handle_data(self, data: str) -> None:
        if self.inside:
            self.cells.append(data)


def html_cells(page: str) -> HtmlCells:
    """``page`` fed to a fresh :class:`HtmlCells`."""
    parser = HtmlCells()
    parser.feed(page)
    return parser
