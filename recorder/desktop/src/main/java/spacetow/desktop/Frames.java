package spacetow.desktop;

import crappy.dynamics.BodyType;
import crappy.dynamics.BodyView;
import crappy.geometry.Aabb;
import crappy.world.BodySnapshot;
import crappy.world.WorldSnapshot;
import java.util.List;
import spacetow.game.GameSession;
import spacetow.game.Phase;
import spacetow.game.Rules;
import spacetow.input.InputFrame;
import spacetow.level.InterludeDef;

/** Copies what the window shows out of a {@link GameSession} into a {@link ViewFrame}. */
final class Frames {
    /** Shown when a level has no static bodies to take bounds from. */
    private static final Aabb FALLBACK_BOUNDS = new Aabb(-10.0, -10.0, 10.0, 10.0);

    private Frames() {
    }

    /**
     * The frame after the session's last update. Reads only the session's public read-only state;
     * writes nothing, so building frames cannot change the simulation.
     *
     * @param input the frame that drove the last update
     */
    static ViewFrame of(GameSession session, InputFrame input, String status) {
        WorldSnapshot world = session.snapshot();
        InterludeDef interlude = session.currentInterlude();
        return new ViewFrame(world, session.updates(), session.level().title(), session.levelIndex() + 1,
                session.level().background(), staticBounds(world), session.phase(), session.levelFuelUsed(),
                session.fuelUsed(), session.cameraCenter(), towInRange(session), session.isTowing(),
                session.isShipFrozen(), input, interlude == null ? List.of() : interlude.lines(), status);
    }

    /** True when pressing tow now would attach the rope: the same distance test the session makes. */
    static boolean towInRange(GameSession session) {
        BodyView ship = session.ship();
        BodyView payload = session.payload();
        if (session.phase() != Phase.PLAYING || session.isTowing() || ship == null || payload == null) {
            return false;
        }
        return ship.transform().apply(Rules.TOW_ANCHOR).distance(payload.centerOfMass()) <= Rules.TOW_RANGE;
    }

    /** Union of the bounds of every static body (the cave walls). */
    static Aabb staticBounds(WorldSnapshot world) {
        Aabb bounds = null;
        for (BodySnapshot body : world.bodies()) {
            if (body.type() == BodyType.STATIC && !body.intangible()) {
                bounds = bounds == null ? body.bounds() : bounds.union(body.bounds());
            }
        }
        return bounds == null ? FALLBACK_BOUNDS : bounds;
    }
}
