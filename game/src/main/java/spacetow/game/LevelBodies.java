package spacetow.game;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.Truncation;
import crappy.geometry.CircleShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.World;
import java.util.ArrayList;
import java.util.List;
import spacetow.level.EngineDefs;
import spacetow.level.LevelDef;
import spacetow.level.Pose;
import spacetow.level.SceneBuilder;
import spacetow.level.ShapeDef;

/**
 * Creates the bodies of a level in a fixed order, so body ids are the same on every run: the
 * level's own scene bodies, then one static body per wall shape, the finish line; and defines the
 * game's own bodies and the rope, which the session adds (the ship and payload are created again,
 * with new ids, on every respawn). Each game body carries its {@link Layer} as tags, mask and user
 * data.
 */
final class LevelBodies {
    private static final PolygonShape SHIP_SHAPE = PolygonShape.of(Rules.SHIP_VERTICES);
    private static final CircleShape PAYLOAD_SHAPE = new CircleShape(Vec2.ZERO, Rules.PAYLOAD_RADIUS);

    private LevelBodies() {
    }

    /** A world with the level's configuration, scene bodies, walls and finish line (no ship or payload yet). */
    static World world(LevelDef level) {
        return build(level).world();
    }

    /**
     * As {@link #world}, also handing back every body and connector created, in creation order:
     * they are still queued, so a restore onto this world must be given them by id.
     */
    static LevelWorld build(LevelDef level) {
        World world = new World(EngineDefs.worldConfig(level.scene().world()));
        SceneBuilder.BuiltScene scene = SceneBuilder.addTo(world, level.scene());
        List<Body> bodies = new ArrayList<>(scene.bodies());
        for (ShapeDef shape : level.walls().shapes()) {
            bodies.add(world.addBody(onLayer(BodyDef.staticBody(EngineDefs.shape(shape)), Layer.WALLS)
                    .withMaterial(level.walls().restitution(), level.walls().friction())));
        }
        Shape finish = new LineShape(level.finishStart(), level.finishEnd());
        bodies.add(world.addBody(onLayer(BodyDef.staticBody(finish), Layer.FINISH_LINE).withIntangible(true)));
        return new LevelWorld(world, List.copyOf(bodies), scene.connectors());
    }

    /** A level's world with the bodies and connectors {@link #build} created for it, in creation order. */
    record LevelWorld(World world, List<Body> bodies, List<Connector> connectors) {
    }

    /** A frozen ship at the level's start pose; the caller sets its callbacks. */
    static BodyDef ship(LevelDef level) {
        return movable(SHIP_SHAPE, Rules.SHIP_DENSITY, level.ship(), Layer.SHIP);
    }

    /** A frozen payload at the level's start pose; the caller sets its callbacks. */
    static BodyDef payload(LevelDef level) {
        return movable(PAYLOAD_SHAPE, Rules.PAYLOAD_DENSITY, level.payload(), Layer.PAYLOAD);
    }

    /** One piece of cosmetic debris. */
    static BodyDef debris(Vec2 at, double angle, Vec2 velocity, double spin) {
        PolygonShape shape = PolygonShape.box(Rules.DEBRIS_HALF_SIZE, Rules.DEBRIS_HALF_SIZE * 0.6);
        return onLayer(BodyDef.dynamic(shape), Layer.DEBRIS)
                .withPosition(at.x(), at.y()).withAngle(angle)
                .withVelocity(velocity.x(), velocity.y()).withAngularVelocity(spin)
                .withDensity(Rules.DEBRIS_DENSITY)
                .withMaterial(Rules.BODY_RESTITUTION, Rules.BODY_FRICTION);
    }

    /**
     * The tow rope between the ship's tow anchor and the payload's centroid. Attached in play, its
     * natural length is implicit ({@link ConnectorDef#IMPLICIT_LENGTH}: measured when it joins the
     * world); rebuilt, it is the recorded one.
     */
    static ConnectorDef rope(Body ship, Body payload, double naturalLength) {
        Vec2 payloadCentroid = payload.shape().massProperties(1.0).centroid();
        return new ConnectorDef(ship, Rules.TOW_ANCHOR, payload, payloadCentroid, naturalLength,
                Rules.ROPE_STIFFNESS, Rules.ROPE_DAMPING,
                Truncation.partialTanh(Rules.ROPE_LIMIT, Rules.ROPE_SAFE_PROPORTION), false);
    }

    private static BodyDef movable(Shape shape, double density, Pose pose, Layer layer) {
        return onLayer(BodyDef.dynamic(shape), layer)
                .withPosition(pose.position().x(), pose.position().y()).withAngle(pose.angle())
                .withDensity(density)
                .withMaterial(Rules.BODY_RESTITUTION, Rules.BODY_FRICTION)
                .withFrozen(true, true);
    }

    private static BodyDef onLayer(BodyDef def, Layer layer) {
        return def.withTags(layer.tag(), layer.canCollideWith()).withUserData(layer);
    }
}
