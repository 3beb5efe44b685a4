"""The Dash layer: everything that knows Dash or Plotly lives here."""
