package spacetow.bench.jmh;

import crappy.dynamics.BodyDef;
import crappy.dynamics.SleepSettings;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.Preset;
import crappy.world.World;
import crappy.world.WorldConfig;
import spacetow.bench.SceneBenchmark;

/**
 * A checkerboard of still bodies, no gravity, sleeping off, preset fast: every update runs the
 * broad phase and the narrow phase over the same pairs and the solver over no contact, so stages
 * can be timed through the public World API alone. Body {@code (row, column)} sits at
 * {@code (pitch · (2 · column + row mod 2), pitch · row)}: its nearest neighbours are the four
 * diagonal ones, {@code pitch · √2} away.
 *
 * <p>{@link #diamonds}: unit boxes turned 45°. A diamond's bounding box is 1.414 wide; its faces
 * are 0.5 from its centre along the diagonals. At pitch 1 each diamond's box overlaps those of its
 * four diagonal neighbours, whose faces are 1.414 − 1 = 0.414 apart: four polygon tests per body,
 * no contact. At pitch 3 no two boxes overlap: the broad phase finds nothing.
 *
 * <p>{@link #circles}: circles of radius 0.5 (rain's). At pitch 0.9 each circle's box (1 wide)
 * overlaps its four diagonal neighbours' (0.9 apart on both axes), whose centres are 1.27 apart, so
 * their surfaces are 0.27 apart: four circle–circle tests per body that find no contact.
 */
final class Lattice {
    private static final double HALF_SIDE = 0.5;
    private static final double RADIUS = 0.5;

    private Lattice() {
    }

    /** {@code side × side} diamonds at {@code pitch}, updated once so the bodies are in. */
    static World diamonds(int side, double pitch) {
        return build(side, pitch, PolygonShape.box(HALF_SIDE, HALF_SIDE), Math.PI / 4);
    }

    /** {@code side × side} circles of radius 0.5 at {@code pitch}, updated once so the bodies are in. */
    static World circles(int side, double pitch) {
        return build(side, pitch, new CircleShape(Vec2.ZERO, RADIUS), 0.0);
    }

    private static World build(int side, double pitch, Shape shape, double angle) {
        WorldConfig config = SceneBenchmark.config(Preset.FAST, SleepSettings.OFF).withGravity(0.0, 0.0);
        World world = new World(config);
        for (int row = 0; row < side; row++) {
            for (int column = 0; column < side; column++) {
                double x = pitch * (2 * column + (row % 2));
                world.addBody(BodyDef.dynamic(shape).withPosition(x, pitch * row).withAngle(angle));
            }
        }
        world.update();
        return world;
    }
}
