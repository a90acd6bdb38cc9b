package crappy.determinism;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Integrator;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.function.DoubleUnaryOperator;

/**
 * A scripted connector scene that exercises every integration path: a swinging chain of discs and
 * boxes on off-centre anchors (so bodies turn, and trig runs every sub-step) with every truncation
 * rule and damping, a kinematic platform pushed by programmer forces, a frozen payload released and
 * towed at update 150, a body removed at 300 and one added at 350, and a force at a local point
 * every update. Collision filtering is off (tags 1, can-collide mask 0), so the hashes pin the
 * integration and bookkeeping alone.
 *
 * <p>The script is a pure function of the update number and the world, looking bodies up by id, so
 * a world restored from a capture replays it identically.
 */
final class DeterminismScene {
    static final int PIVOT = 1;
    static final int CHAIN_FIRST = 2;
    static final int CHAIN_LENGTH = 6;
    static final int PLATFORM = CHAIN_FIRST + CHAIN_LENGTH;
    static final int PAYLOAD = PLATFORM + 1;

    private DeterminismScene() {
    }

    static World build(WorldConfig config) {
        World world = new World(config);
        world.addBody(quiet(BodyDef.staticBody(new LineShape(new Vec2(-20, -10), new Vec2(20, -10)))));
        Body pivot = world.addBody(quiet(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(0, 5)));
        Body previous = pivot;
        for (int i = 0; i < CHAIN_LENGTH; i++) {
            Shape shape = i % 2 == 0 ? CircleShape.of(0.3) : PolygonShape.box(0.4, 0.2);
            Body link = world.addBody(quiet(BodyDef.dynamic(shape).withPosition(1.2 * (i + 1), 5 - 0.3 * i)
                    .withAngle(0.1 * i).withDensity(1 + 0.5 * i)));
            Vec2 anchorOnPrevious = previous == pivot ? Vec2.ZERO : new Vec2(0.25, 0.1);
            world.addConnector(new ConnectorDef(previous, anchorOnPrevious, link, new Vec2(-0.2, 0.05),
                    ConnectorDef.IMPLICIT_LENGTH, 400 + 100 * i, 2.0, truncation(i), i % 2 == 0));
            previous = link;
        }
        world.addBody(quiet(BodyDef.kinematic(PolygonShape.box(1.0, 0.1)).withPosition(-3, 0).withVelocity(0.5, 0)));
        world.addBody(quiet(BodyDef.dynamic(PolygonShape.box(0.5, 0.3)).withPosition(4, 1).withFrozen(true, true)));
        return world;
    }

    private static DoubleUnaryOperator truncation(int i) {
        switch (i % 4) {
            case 0:
                return Truncation.none();
            case 1:
                return Truncation.tanh(200);
            case 2:
                return Truncation.partialTanh(150, 0.75);
            default:
                return Truncation.standard(300);
        }
    }

    private static BodyDef quiet(BodyDef def) {
        return def.withTags(1, 0);
    }

    /** The script's inputs for update number {@code next} (1-based), applied just before it. */
    static void beforeUpdate(World world, long next) {
        Body first = byId(world, CHAIN_FIRST);
        first.applyForceAtLocalPoint(3 * DMath.sin(0.1 * next), 2 * DMath.cos(0.05 * next), 0.3, 0.0);
        Body platform = byId(world, PLATFORM);
        if (next % 25 == 0) {
            platform.applyTorque(platform.inertia() * 0.5);
            platform.applyForce(0, platform.mass() * DMath.sin(0.01 * next));
        }
        if (next == 150) {
            Body payload = byId(world, PAYLOAD);
            payload.setPositionFrozen(false);
            payload.setRotationFrozen(false);
            world.addConnector(ConnectorDef.between(byId(world, CHAIN_FIRST + CHAIN_LENGTH - 1), payload, 800)
                    .withAnchors(new Vec2(0.2, -0.1), Vec2.ZERO).withDamping(10)
                    .withTruncation(Truncation.partialTanh(150, 0.75)).withCollisionsEnabled(false));
        }
        if (next == 300) {
            world.removeBody(byId(world, CHAIN_FIRST + 3));
        }
        if (next == 350) {
            world.addBody(quiet(BodyDef.dynamic(PolygonShape.box(0.2, 0.2)).withPosition(1, 8)
                    .withAngularVelocity(2.0).withVelocity(0.3, 0)));
        }
    }

    static Body byId(World world, int id) {
        return world.body(id);
    }

    /** Builds the scene, runs {@code updates} updates and returns the state hash after each. */
    static long[] hashes(WorldConfig config, int updates) {
        World world = build(config);
        world.update();
        long[] out = new long[updates];
        out[0] = world.stateHash();
        for (int i = 1; i < updates; i++) {
            beforeUpdate(world, world.updateCount() + 1);
            out[i] = world.update();
        }
        return out;
    }

    /** Runs an existing world on from its current update to {@code lastUpdate}, returning each hash. */
    static long[] continueTo(World world, int lastUpdate) {
        int count = (int) (lastUpdate - world.updateCount());
        long[] out = new long[count];
        for (int i = 0; i < count; i++) {
            beforeUpdate(world, world.updateCount() + 1);
            out[i] = world.update();
        }
        return out;
    }

    /** A lighter configuration (10 iterations of 2 sub-steps) for runs in interpreted child JVMs. */
    static WorldConfig light(Integrator integrator) {
        return WorldConfig.DEFAULT.withIterations(10).withIntegrator(integrator);
    }
}
