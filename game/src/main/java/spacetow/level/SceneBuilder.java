package spacetow.level;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Connector;
import crappy.dynamics.Joint;
import crappy.dynamics.ConnectorDef;
import crappy.world.World;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Builds engine objects from a checked scene: bodies in file order (so their ids follow it), then
 * connectors, then joints, each in file order. Reads: a {@link SceneDef}; writes: bodies and connectors queued into a
 * world, which joins them at the start of its next update.
 */
public final class SceneBuilder {
    private SceneBuilder() {
    }

    /** A new world with the scene's configuration, bodies and connectors. */
    public static BuiltScene build(SceneDef scene) {
        World world = new World(EngineDefs.worldConfig(scene.world()));
        return addTo(world, scene);
    }

    /** Adds the scene's bodies and connectors to {@code world}. */
    public static BuiltScene addTo(World world, SceneDef scene) {
        List<Body> bodies = new ArrayList<>();
        Map<String, Body> named = new LinkedHashMap<>();
        for (BodyDef def : bodyDefs(scene)) {
            bodies.add(world.addBody(def));
        }
        for (int i = 0; i < scene.bodies().size(); i++) {
            String name = scene.bodies().get(i).name();
            if (name != null) {
                named.put(name, bodies.get(i));
            }
        }
        List<Connector> connectors = new ArrayList<>();
        for (spacetow.level.ConnectorDef c : scene.connectors()) {
            connectors.add(world.addConnector(new ConnectorDef(named.get(c.bodyA()), c.anchorA(),
                    named.get(c.bodyB()), c.anchorB(),
                    Double.isNaN(c.naturalLength()) ? ConnectorDef.IMPLICIT_LENGTH : c.naturalLength(),
                    c.stiffness(), c.damping(), EngineDefs.truncation(c.truncation()), c.collide())));
        }
        List<Joint> joints = new ArrayList<>();
        for (spacetow.level.JointDef j : scene.joints()) {
            joints.add(world.addJoint(EngineDefs.joint(j, named.get(j.bodyA()), named.get(j.bodyB()))));
        }
        return new BuiltScene(world, bodies, named, connectors, joints);
    }

    private static List<BodyDef> bodyDefs(SceneDef scene) {
        List<BodyDef> defs = new ArrayList<>();
        for (spacetow.level.BodyDef b : scene.bodies()) {
            defs.add(BodyDef.of(EngineDefs.bodyType(b.type()), EngineDefs.shape(b.shape()))
                    .withPosition(b.position().x(), b.position().y())
                    .withAngle(b.angle())
                    .withVelocity(b.velocity().x(), b.velocity().y())
                    .withAngularVelocity(b.angularVelocity())
                    .withDensity(b.density())
                    .withMaterial(b.restitution(), b.friction())
                    .withTags(b.tags(), b.canCollideWith())
                    .withIntangible(b.intangible())
                    .withFrozen(b.frozenPosition(), b.frozenRotation())
                    .withMass(b.mass(), b.inertia())
                    .withScript(b.script() == null ? null
                            : b.script().toEngine(b.position().x(), b.position().y(), b.angle())));
        }
        return defs;
    }

    /** A built scene: its world, its bodies in file order, the named ones by name, its connectors and joints. */
    public record BuiltScene(World world, List<Body> bodies, Map<String, Body> named, List<Connector> connectors,
            List<Joint> joints) {
    }
}
