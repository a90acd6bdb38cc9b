/**
 * The world and its update loop: {@link crappy.world.World} (stages, queued changes, capture and
 * restore), {@link crappy.world.WorldConfig}, the immutable {@link crappy.world.WorldSnapshot}
 * published after every update, and the {@link crappy.world.StateHash}. See docs/step-pipeline.md
 * and docs/engine.md.
 */
package crappy.world;
