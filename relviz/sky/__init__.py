"""The sky wing: the star catalogue and Milky Way (catalog), the named stars and places a view or a
lesson can point at (named), and where a view shows them, with the silhouette's edge, the Einstein
ring and the angle scale (labels). No Qt, no OpenGL."""
