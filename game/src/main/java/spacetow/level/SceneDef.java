package spacetow.level;

import java.util.List;

/** A plain engine scene: world configuration, bodies, connectors and joints, no game rules. */
public record SceneDef(String name, WorldDef world, List<BodyDef> bodies, List<ConnectorDef> connectors,
        List<JointDef> joints) {
    public SceneDef {
        bodies = List.copyOf(bodies);
        connectors = List.copyOf(connectors);
        joints = List.copyOf(joints);
    }
}
