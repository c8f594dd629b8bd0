"""PedNav's GUI: plugin class, replay dock, layer styling."""
