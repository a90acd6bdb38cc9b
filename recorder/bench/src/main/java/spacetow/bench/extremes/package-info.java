/**
 * Scenes that push the engine to its numerical extremes, each measuring one figure against a
 * closed-form or untranslated reference: mass ratios, speeds against thin walls, sizes, distance
 * from the origin, stiff connectors, long runs and the range of deltaT. The engine's fast tests run
 * them at small sizes; {@code spacetow bench extremes} runs them at full length
 * ({@code spacetow.bench.extremes.ExtremesReport} in the recorder, which times them outside the engine). Results and limits: docs/stability.md.
 */
package spacetow.bench.extremes;
