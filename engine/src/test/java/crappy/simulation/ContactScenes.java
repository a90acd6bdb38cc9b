package crappy.simulation;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.EdgeShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.World;

/** Builders shared by the contact scenario tests. */
final class ContactScenes {
    private ContactScenes() {
    }

    /** A static one-way floor edge along y = 0 from x = -half to x = +half, facing up. */
    static Body floor(World world, double half, double friction, double restitution) {
        EdgeShape edge = new EdgeShape(new Vec2(-half, 0), new Vec2(half, 0), 0.5);
        return world.addBody(BodyDef.staticBody(edge).withMaterial(restitution, friction));
    }

    static Body dynamic(World world, Shape shape, double x, double y, double friction, double restitution) {
        return world.addBody(BodyDef.dynamic(shape).withPosition(x, y).withMaterial(restitution, friction));
    }
}
