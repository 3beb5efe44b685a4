"""suspdash: the Dash app. `python app.py` runs Dash's own server; gunicorn serves `app:server`."""

from __future__ import annotations

import html
import os
from pathlib import Path
from urllib.parse import parse_qsl, urlsplit

import flask
from dash import Dash
from werkzeug.datastructures import MultiDict

from suspdash.ui import classroom, plotlyjs, polyfill, readouts
from suspdash.ui.callbacks import localize, register
from suspdash.ui.i18n import LANG_NAMES, lang_or_default, tr
from suspdash.ui.layout import build_layout
from suspdash.ui.replies import share_replies
from suspdash.ui.rooms import open_store
from suspdash.ui.serving import MAX_BODY_BYTES, Settings, harden
from suspdash.ui.static import compress_assets


def link_mode(query) -> tuple[str, bool]:
    """The language and the presentation mode a link's query (a ``MultiDict``) names:
    ``lang`` (else English) and ``present=1``."""
    return lang_or_default(query.get("lang")), query.get("present") == "1"


class SuspdashApp(Dash):
    """Dash with this app's page: in the link's language (``?lang=ja``), so ``<html lang>``
    and the title are right from the first paint (assets/suspdash.js keeps them so after a
    switch on the page), with its readout tables drawn in the browser from their store
    (:func:`suspdash.ui.readouts.register`), and without Dash's polyfill
    (:mod:`suspdash.ui.polyfill`).

    The page's first paint is its header (the title and the introduction, in the link's
    language) and a line saying the plots load: a phone reads them while the scripts
    load and run. assets/style.css hides it the moment Dash has drawn the page, whose
    header then stands where it stood."""

    #: The page, from the parts Dash hands :meth:`interpolate_index` (Dash's own index
    #: with ``lang``).
    PAGE = """<!DOCTYPE html>
<html lang="{lang}">
    <head>
        {metas}
        <title>{title}</title>
        {favicon}
        {css}
    </head>
    <body>
        {skeleton}
        {app_entry}
        <footer>
            {config}
            {scripts}
            {renderer}
        </footer>
    </body>
</html>"""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        readouts.register(self)

    def interpolate_index(self, **kwargs) -> str:
        lang, present = link_mode(flask.request.args)
        scripts = polyfill.page_scripts(kwargs["scripts"], self.config.requests_pathname_prefix)
        parts = dict(kwargs, scripts=scripts, lang=lang,
                     title=html.escape(tr(lang, "page_title")),
                     skeleton=self.skeleton(lang, present))
        return self.PAGE.format(**parts)

    @staticmethod
    def skeleton(lang: str, present: bool) -> str:
        """The header the page paints first (presentation mode shows no introduction),
        beside the room its language switch takes (hidden and inert: its controls come
        with Dash), so the title and the introduction stand as they will."""
        t = {k: html.escape(tr(lang, k)) for k in ("intro", "title", "loading", "present",
                                                    "language")}
        intro = "" if present else f"<p>{t['intro']}</p>"
        # the markup of layout.py's switch as Dash draws it, without ids or names
        options = "".join(
            f'<label class="dash-options-list-option dash-radioitems-inline">'
            f'<span class="dash-options-list-option-wrapper"><input type="radio" '
            f'class="dash-options-list-option-checkbox" tabindex="-1" disabled></span>'
            f'<span class="dash-options-list-option-text"><span>{html.escape(name)}</span>'
            f'</span></label>' for name in LANG_NAMES.values())
        switch = (f'<div class="lang" aria-hidden="true"><button class="present-button" '
                  f'tabindex="-1" disabled><span>{t["present"]}</span></button>'
                  f'<label><span>{t["language"]}</span></label>'
                  f'<div class="dash-options-list dash-radioitems">{options}</div></div>')
        return (f'<div class="page skeleton{" present" if present else ""}">'
                f'<header class="header"><div class="header-text">'
                f'<h1>{t["title"]}</h1>{intro}</div>{switch}</header>'
                f'<p class="skeleton-status" role="status">{t["loading"]}</p></div>')


def page_layout():
    """The page in the language and presentation mode of the link that asks for it: Dash's
    layout request comes from that page, and names it in its Referer (sent to this origin
    only, Referrer-Policy ``same-origin``). Without one, English."""
    page = build_layout()
    referrer = flask.request.referrer if flask.has_request_context() else None
    lang, present = link_mode(MultiDict(parse_qsl(urlsplit(referrer or "").query)))
    return localize(page, lang, present) if lang != "en" or present else page


def create_app(settings: Settings | None = None) -> Dash:
    """A fresh app: layout, the callbacks, security headers, the request guard,
    optional auth and the shared replies (:mod:`suspdash.ui.replies`).

    ``settings`` default to the environment (see README "Deploy"); assets/ is
    found next to this file.
    """
    settings = Settings.from_env() if settings is None else settings
    app = SuspdashApp(
        __name__,
        title=tr("en", "page_title"),   # assets/suspdash.js follows the language
        update_title=None,
        compress=True,
        health_endpoint="health",
        serve_locally=True,
        url_base_pathname=settings.url_prefix,
        # plotly.js's partial bundle (and its locales) before Dash's scripts: dcc.Graph
        # then uses it
        external_scripts=plotlyjs.scripts(settings.url_prefix),
        assets_path_ignore=plotlyjs.ASSETS_PATH_IGNORE,
    )
    compress_assets(app.server, settings.url_prefix,
                    Path(settings.precompressed_dir) if settings.precompressed_dir else None)
    app.layout = page_layout
    # Dash embeds the layout of a layout function in every page for the browser to check
    # the callbacks against (74 kB of JSON, 30 ms to write a page); without it, the
    # browser checks them against the layout it is sent, which is the whole page too
    app.validation_layout = None
    register(app)
    classroom.register(app, open_store(settings.redis_url, settings.data_dir),
                       settings.url_prefix)
    harden(app, settings)
    # the followers of one state share its reply (where no proxy's cache does)
    share_replies(app.server, settings.url_prefix + "_dash-update-component", MAX_BODY_BYTES)
    return app


app = create_app()
server = app.server

if __name__ == "__main__":
    app.run(host=os.environ.get("HOST", "127.0.0.1"), port=int(os.environ.get("PORT", "8050")),
            debug=os.environ.get("DASH_DEBUG", "").lower() in ("1", "true"))
