package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ImpulseTiming;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Small fast bodies (a radius-0.1 circle, a 0.16 × 0.1 box) against thin walls (a zero-thickness
 * edge, a line). Shots come from random directions at random points of the wall; the body's centre
 * must stay on the side it started on while it is over the wall (|x| within the wall's half
 * length plus the body's reach): a shot that glances off and flies past the wall's end may fall
 * below it under gravity without having crossed it.
 *
 * <p>At the default configuration (100 iterations of 0.2 ms per update), 100 shots at 500 units/s
 * from 3 to 4 units away: the circle moves its own radius every iteration, so without speculative
 * contacts it would cross a zero-thickness line.
 *
 * <p>With {@link ImpulseTiming#THIS_ITERATION} at one iteration per update ({@link CoarseSettings}),
 * 25 shots at 100 m/s from two to three updates' travel away: the bodies move 1.7 to 2 m per
 * iteration, ten to twenty of their own sizes, so only a contact found while still apart can stop
 * them. Before the allowance counted the next iteration's motion, every such shot passed: a
 * speculative point's allowance s/(f·h) − v₀ is never below the approach speed, so it never pushed.
 */
class TunnellingTest {
    private static final Shape EDGE = new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.0);
    private static final Shape LINE = new LineShape(new Vec2(-5, 0), new Vec2(5, 0));
    private static final Shape CIRCLE = CircleShape.of(0.1);
    private static final Shape BOX = PolygonShape.box(0.08, 0.05);
    private static final double WALL_HALF_LENGTH = 5.0;
    /** The largest distance from either bullet's centre to its boundary: the box's half diagonal, 0.094. */
    private static final double BULLET_REACH = 0.1;

    /**
     * How shots are fired: at {@code config}, {@code shots} of them at {@code speed}, each starting
     * {@code unit·(offset + r)} before its aim point on the wall, r uniform in [0, 1).
     */
    record Salvo(WorldConfig config, double speed, int shots, double unit, double offset) {
        static Salvo atDefaults() {
            return new Salvo(WorldConfig.DEFAULT, 500.0, 100, 1.0, 3.0);
        }

        static Salvo coarse(WorldConfig config) {
            double speed = 100.0;
            return new Salvo(config, speed, 25, speed * config.deltaT(), 2.0);
        }

        @Override
        public String toString() {
            return CoarseSettings.label(config) + " at " + speed;
        }
    }

    /** Every wall and bullet, at the defaults with seeds 1 to 4, then at each coarse setting with the next four. */
    static Stream<Arguments> salvos() {
        List<Arguments> out = new ArrayList<>();
        addSalvo(out, Salvo.atDefaults(), 1);
        List<WorldConfig> coarse = CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1);
        for (int i = 0; i < coarse.size(); i++) {
            addSalvo(out, Salvo.coarse(coarse.get(i)), 1 + 4L * i);
        }
        return out.stream();
    }

    private static void addSalvo(List<Arguments> out, Salvo salvo, long firstSeed) {
        out.add(Arguments.of(salvo, Named.of("edge", EDGE), Named.of("circle", CIRCLE), firstSeed));
        out.add(Arguments.of(salvo, Named.of("line", LINE), Named.of("circle", CIRCLE), firstSeed + 1));
        out.add(Arguments.of(salvo, Named.of("edge", EDGE), Named.of("box", BOX), firstSeed + 2));
        out.add(Arguments.of(salvo, Named.of("line", LINE), Named.of("box", BOX), firstSeed + 3));
    }

    @ParameterizedTest(name = "{0}: {2} at a {1}, seed {3}")
    @MethodSource("salvos")
    void fastSmallBodiesNeverPassAThinWall(Salvo salvo, Shape wall, Shape bullet, long seed) {
        Random rnd = new Random(seed);
        for (int shot = 0; shot < salvo.shots(); shot++) {
            World world = new World(salvo.config());
            world.addBody(BodyDef.staticBody(wall).withMaterial(rnd.nextDouble(), 0.3));
            double aim = (rnd.nextDouble() - 0.5) * 1.6; // from -46° to +46° off the normal
            double x = (rnd.nextDouble() - 0.5) * 8;
            Vec2 dir = new Vec2(DMath.sin(aim), -DMath.cos(aim));
            Vec2 start = new Vec2(x, 0).minus(dir.times(salvo.unit() * (salvo.offset() + rnd.nextDouble())));
            double speed = salvo.speed();
            Body b = world.addBody(BodyDef.dynamic(bullet).withPosition(start.x(), start.y())
                    .withAngle(rnd.nextDouble() * 6).withVelocity(dir.x() * speed, dir.y() * speed)
                    .withMaterial(rnd.nextDouble(), 0.3));
            for (int u = 0; u < 10; u++) {
                world.update();
                double y = b.centerOfMass().y();
                boolean overWall = Math.abs(b.centerOfMass().x()) <= WALL_HALF_LENGTH + BULLET_REACH;
                int s = shot;
                int step = u;
                assertTrue(y > 0 || !overWall, () -> salvo + ": " + bullet.kind() + " shot " + s + " passed through the "
                        + wall.kind() + " at update " + step + ": centre y = " + y);
            }
        }
    }
}
