/**
 * Collision shapes and their mass: {@link crappy.geometry.CircleShape}, {@link
 * crappy.geometry.EdgeShape} (one-way wall), {@link crappy.geometry.LineShape} (two-way wall),
 * {@link crappy.geometry.PolygonShape} (convex), their world-space {@link crappy.geometry.Aabb}
 * bounds and {@link crappy.geometry.MassProperties} about the body origin. All shapes are
 * immutable, body-local, and validate their input on construction.
 */
package crappy.geometry;
