package reference;

import crappy.dynamics.BodyDef;
import crappy.geometry.MassProperties;
import crappy.math.Vec2;
import java.util.List;
import org.jbox2d.collision.shapes.CircleShape;
import org.jbox2d.collision.shapes.EdgeShape;
import org.jbox2d.collision.shapes.MassData;
import org.jbox2d.collision.shapes.PolygonShape;
import org.jbox2d.collision.shapes.Shape;
import org.jbox2d.common.Settings;
import org.jbox2d.dynamics.Body;
import org.jbox2d.dynamics.BodyType;
import org.jbox2d.dynamics.FixtureDef;
import org.jbox2d.dynamics.World;

/**
 * A scene converted to JBox2D 2.2.1.1, one JBox2D body with one fixture per CRAPPY body, in the same
 * order: static or dynamic type, origin position, angle, velocity of the centre of mass, angular
 * velocity, density, friction and restitution copied (to float, JBox2D's precision).
 *
 * <p>Shapes: a circle maps to a CircleShape (radius and centre). JBox2D collides polygons with a
 * skin of {@code Settings.polygonRadius} (0.01) around them, so a polygon maps to a PolygonShape inset
 * by that radius: its collision outline is then CRAPPY's (up to corners rounded by 0.01), and boxes
 * that touch in the scene touch in JBox2D instead of starting 0.02 deep in each other. Its mass,
 * centroid and inertia are set to CRAPPY's, which the smaller core alone would not have. A one-way
 * edge maps to a two-sided EdgeShape with ghost vertices from {@link EdgeNeighbours}; it keeps its
 * skin (insetting a chain of edges would open its joints), so bodies stop about 0.01 short of the
 * edge (less the 0.005 slop JBox2D lets them sink), and it has no depth behind it.
 * Materials combine as in CRAPPY: friction √(μA·μB), restitution max(eA, eB); JBox2D bounces only
 * above 1 m/s of approach. Steps are 1/60 s with 8 velocity and 3 position iterations; continuous
 * collision (time of impact against static bodies) is on, as by default. {@code sleep} is JBox2D's
 * resting-body optimisation: bodies at rest for 0.5 s stop being simulated.
 */
final class JBox2dWorld implements ReferenceWorld {
    private static final float STEP = 1f / 60f;
    private static final int VELOCITY_ITERATIONS = 8;
    private static final int POSITION_ITERATIONS = 3;
    private final World world = new World(new org.jbox2d.common.Vec2(0f, -10f));
    private final Body[] bodies;

    JBox2dWorld(List<BodyDef> defs, boolean sleep) {
        world.setAllowSleep(sleep);
        EdgeNeighbours neighbours = new EdgeNeighbours(defs);
        bodies = new Body[defs.size()];
        for (int i = 0; i < bodies.length; i++) {
            bodies[i] = add(defs.get(i), shape(defs.get(i), neighbours, i));
        }
    }

    private Body add(BodyDef def, Shape shape) {
        org.jbox2d.dynamics.BodyDef bd = new org.jbox2d.dynamics.BodyDef();
        bd.type = switch (def.type()) {
            case STATIC -> BodyType.STATIC;
            case DYNAMIC -> BodyType.DYNAMIC;
            case KINEMATIC -> throw new IllegalArgumentException("body type must be static or dynamic but was kinematic");
        };
        bd.position.set(vec(def.position()));
        bd.angle = (float) def.angle();
        bd.linearVelocity.set(vec(def.velocity()));
        bd.angularVelocity = (float) def.angularVelocity();
        Body body = world.createBody(bd);
        FixtureDef fd = new FixtureDef();
        fd.shape = shape;
        fd.density = (float) def.density();
        fd.friction = (float) def.friction();
        fd.restitution = (float) def.restitution();
        body.createFixture(fd);
        if (def.type() == crappy.dynamics.BodyType.DYNAMIC) {
            body.setMassData(massData(def));
        }
        return body;
    }

    private static Shape shape(BodyDef def, EdgeNeighbours neighbours, int i) {
        if (def.shape() instanceof crappy.geometry.CircleShape c) {
            CircleShape circle = new CircleShape();
            circle.m_radius = (float) c.radius();
            circle.m_p.set(vec(c.center()));
            return circle;
        }
        if (def.shape() instanceof crappy.geometry.PolygonShape p) {
            org.jbox2d.common.Vec2[] vertices = inset(p, Settings.polygonRadius);
            PolygonShape polygon = new PolygonShape();
            polygon.set(vertices, vertices.length);
            return polygon;
        }
        if (def.shape() instanceof crappy.geometry.EdgeShape e) {
            EdgeShape edge = new EdgeShape();
            edge.set(vec(e.start()), vec(e.end()));
            if (neighbours.before(i) != null) {
                edge.m_vertex0.set(vec(neighbours.before(i)));
                edge.m_hasVertex0 = true;
            }
            if (neighbours.after(i) != null) {
                edge.m_vertex3.set(vec(neighbours.after(i)));
                edge.m_hasVertex3 = true;
            }
            return edge;
        }
        throw new IllegalArgumentException("body " + i + " shape must be a circle, polygon or edge but was "
                + def.shape().kind());
    }

    /**
     * The polygon's vertices moved inwards so every face lies {@code r} inside the original's: each
     * vertex goes along the bisector of its two outward face normals a and b by r / cos(half the
     * angle between them), which is r · (a + b) / (1 + a·b).
     */
    private static org.jbox2d.common.Vec2[] inset(crappy.geometry.PolygonShape p, double r) {
        int n = p.vertexCount();
        org.jbox2d.common.Vec2[] vertices = new org.jbox2d.common.Vec2[n];
        for (int k = 0; k < n; k++) {
            Vec2 a = p.normals().get((k + n - 1) % n);
            Vec2 b = p.normals().get(k);
            double scale = r / (1.0 + a.dot(b));
            vertices[k] = new org.jbox2d.common.Vec2((float) (p.vertexX(k) - scale * (a.x() + b.x())),
                    (float) (p.vertexY(k) - scale * (a.y() + b.y())));
        }
        return vertices;
    }

    /** CRAPPY's mass, centroid and inertia about the origin, so the inset polygon loses no mass. */
    private static MassData massData(BodyDef def) {
        MassProperties mp = def.shape().massProperties(def.density());
        MassData data = new MassData();
        data.mass = (float) mp.mass();
        data.center.set(vec(mp.centroid()));
        data.I = (float) mp.inertiaAboutOrigin();
        return data;
    }

    private static org.jbox2d.common.Vec2 vec(Vec2 v) {
        return new org.jbox2d.common.Vec2((float) v.x(), (float) v.y());
    }

    @Override
    public void step() {
        world.step(STEP, VELOCITY_ITERATIONS, POSITION_ITERATIONS);
    }

    @Override
    public int bodyCount() {
        return world.getBodyCount();
    }

    @Override
    public double mass(int i) {
        return bodies[i].getMass();
    }

    @Override
    public double originX(int i) {
        return bodies[i].getPosition().x;
    }

    @Override
    public double originY(int i) {
        return bodies[i].getPosition().y;
    }

    @Override
    public double angle(int i) {
        return bodies[i].getAngle();
    }
}
