package reference;

import crappy.dynamics.BodyDef;
import crappy.math.Vec2;
import java.util.List;
import org.dyn4j.dynamics.Body;
import org.dyn4j.geometry.Circle;
import org.dyn4j.geometry.Convex;
import org.dyn4j.geometry.Link;
import org.dyn4j.geometry.MassType;
import org.dyn4j.geometry.Polygon;
import org.dyn4j.geometry.Vector2;
import org.dyn4j.world.World;

/**
 * A scene converted to dyn4j 5.0.2, one dyn4j body with one fixture per CRAPPY body, in the same
 * order: static bodies get infinite mass, dynamic ones the mass of their fixture; origin position,
 * angle, velocity of the centre of mass, angular velocity, density, friction and restitution copied.
 *
 * <p>Shapes: a circle maps to a Circle moved to its centre; a polygon to a Polygon with the same
 * (anticlockwise) vertices; a one-way edge to a Link from its end to its start (so the link's front,
 * its direction turned clockwise, is the edge's face) whose previous and next links carry the
 * neighbouring edges from {@link EdgeNeighbours}. Links collide on both sides, but dyn4j's default
 * link post-processor drops or turns contacts near a joint whose normal is behind the chain, which
 * smooths the joints; links have no depth behind them. dyn4j's default mixer combines
 * materials as CRAPPY does (friction √(μA·μB), restitution max(eA, eB)) and bounces only above
 * 1 m/s of approach (its default restitution velocity). Steps are 1/60 s at dyn4j's default solver
 * iterations (6 velocity, 2 position) with its default continuous collision detection (all bodies).
 * {@code rest} is dyn4j's resting-body optimisation, at-rest detection: bodies slow for 0.5 s stop
 * being simulated.
 */
final class Dyn4jWorld implements ReferenceWorld {
    private final World<Body> world = new World<>();
    private final Body[] bodies;

    Dyn4jWorld(List<BodyDef> defs, boolean rest) {
        world.setGravity(0.0, -10.0);
        world.getSettings().setStepFrequency(1.0 / 60.0);
        world.getSettings().setAtRestDetectionEnabled(rest);
        EdgeNeighbours neighbours = new EdgeNeighbours(defs);
        bodies = new Body[defs.size()];
        for (int i = 0; i < bodies.length; i++) {
            bodies[i] = add(defs.get(i), shape(defs.get(i), neighbours, i));
        }
    }

    private Body add(BodyDef def, Convex shape) {
        Body body = new Body();
        body.addFixture(shape, def.density(), def.friction(), def.restitution());
        body.setMass(switch (def.type()) {
            case STATIC -> MassType.INFINITE;
            case DYNAMIC -> MassType.NORMAL;
            case KINEMATIC -> throw new IllegalArgumentException("body type must be static or dynamic but was kinematic");
        });
        body.getTransform().setTranslation(def.position().x(), def.position().y());
        body.getTransform().setRotation(def.angle());
        body.setLinearVelocity(def.velocity().x(), def.velocity().y());
        body.setAngularVelocity(def.angularVelocity());
        world.addBody(body);
        return body;
    }

    private static Convex shape(BodyDef def, EdgeNeighbours neighbours, int i) {
        if (def.shape() instanceof crappy.geometry.CircleShape c) {
            Circle circle = new Circle(c.radius());
            circle.translate(c.center().x(), c.center().y());
            return circle;
        }
        if (def.shape() instanceof crappy.geometry.PolygonShape p) {
            Vector2[] vertices = new Vector2[p.vertexCount()];
            for (int k = 0; k < vertices.length; k++) {
                vertices[k] = new Vector2(p.vertexX(k), p.vertexY(k));
            }
            return new Polygon(vertices);
        }
        if (def.shape() instanceof crappy.geometry.EdgeShape e) {
            // reversed: a link's front is its direction turned clockwise, a CRAPPY edge's face anticlockwise
            Link link = new Link(vec(e.end()), vec(e.start()));
            // the neighbours are stand-in links in this body's frame: a link reads only their geometry
            if (neighbours.after(i) != null) {
                link.setPrevious(new Link(vec(neighbours.after(i)), vec(e.end())));
            }
            if (neighbours.before(i) != null) {
                link.setNext(new Link(vec(e.start()), vec(neighbours.before(i))));
            }
            return link;
        }
        throw new IllegalArgumentException("body " + i + " shape must be a circle, polygon or edge but was "
                + def.shape().kind());
    }

    private static Vector2 vec(Vec2 v) {
        return new Vector2(v.x(), v.y());
    }

    @Override
    public void step() {
        world.step(1);
    }

    @Override
    public int bodyCount() {
        return world.getBodyCount();
    }

    @Override
    public double mass(int i) {
        return bodies[i].getMass().getMass();
    }

    @Override
    public double originX(int i) {
        return bodies[i].getTransform().getTranslationX();
    }

    @Override
    public double originY(int i) {
        return bodies[i].getTransform().getTranslationY();
    }

    @Override
    public double angle(int i) {
        return bodies[i].getTransform().getRotationAngle();
    }
}
