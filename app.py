"""suspdash: the Dash app. `python app.py` runs Dash's own server; gunicorn serves `app:server`."""

from __future__ import annotations

import os

from dash import Dash

from suspdash.ui.callbacks import register
from suspdash.ui.layout import build_layout


def create_app() -> Dash:
    """A fresh app: layout and the one callback; assets/ is found next to this file."""
    app = Dash(
        __name__,
        title="suspdash: LQ optimal suspension regulator",
        update_title=None,
        compress=True,
        health_endpoint="health",
        serve_locally=True,
    )
    app.layout = build_layout
    register(app)
    return app


app = create_app()
server = app.server

if __name__ == "__main__":
    app.run(host=os.environ.get("HOST", "127.0.0.1"), port=int(os.environ.get("PORT", "8050")),
            debug=os.environ.get("DASH_DEBUG", "").lower() in ("1", "true"))
