package spacetow.bench.jmh;

import crappy.dynamics.BodyDef;
import crappy.dynamics.SleepSettings;
import crappy.geometry.PolygonShape;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import spacetow.bench.SceneBenchmark;

/**
 * A checkerboard of still unit boxes turned 45° (diamonds), no gravity, sleeping off, preset fast:
 * every update runs the broad phase and the narrow phase over the same pairs and the solver over no
 * contact, so stages can be timed through the public World API alone.
 *
 * <p>A diamond's bounding box is 1.414 wide; its faces are 0.5 from its centre along the diagonals.
 * At pitch 1 (diamonds on the squares of one colour) each diamond's box overlaps those of its four
 * diagonal neighbours, whose faces are 1.414 − 1 = 0.414 apart: four narrow-phase tests per body, no
 * contact. At pitch 3 no two boxes overlap: the broad phase finds nothing.
 */
final class DiamondLattice {
    private static final double HALF_SIDE = 0.5;

    private DiamondLattice() {
    }

    /** A world of {@code side × side} diamonds at {@code pitch}, updated once so the bodies are in. */
    static World build(int side, double pitch) {
        WorldConfig config = SceneBenchmark.config(Preset.FAST, SleepSettings.OFF).withGravity(0.0, 0.0);
        World world = new World(config);
        for (int row = 0; row < side; row++) {
            for (int column = 0; column < side; column++) {
                double x = pitch * (2 * column + (row % 2));
                world.addBody(BodyDef.dynamic(PolygonShape.box(HALF_SIDE, HALF_SIDE))
                        .withPosition(x, pitch * row).withAngle(Math.PI / 4));
            }
        }
        world.update();
        return world;
    }
}
