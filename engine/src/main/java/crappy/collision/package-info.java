/**
 * Collision detection without bodies: the broad phase ({@link crappy.collision.StaticIndex} for
 * static geometry, built once; {@link crappy.collision.BroadPhase} for moving bodies, every
 * iteration) and the narrow phase ({@link crappy.collision.NarrowPhase}, producing
 * {@link crappy.collision.Manifold}s for every pair of shape kinds). The contact solver that uses
 * them lives in {@code crappy.dynamics}; see docs/collision.md.
 */
package crappy.collision;
