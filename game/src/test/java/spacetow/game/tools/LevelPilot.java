package spacetow.game.tools;

import crappy.math.Vec2;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.input.InputScriptWriter;
import spacetow.level.LevelCatalog;

/**
 * Designs the fixture scripts of a shipped level with the {@link Autopilot} and prints one (or
 * writes it to a file): {@code LevelPilot <level number> complete|crash|lose [output file]}.
 * The route of each level is a list of waypoints: in to the payload, hover and tow, back out past
 * the finish line. {@code crash} lets the ship fall onto the cave floor and then respawns;
 * {@code lose} tows the payload, then lets ship and payload drop so that the payload hits the
 * floor, and then respawns.
 */
public final class LevelPilot {
    private LevelPilot() {
    }

    public static void main(String[] args) throws IOException {
        int level = Integer.parseInt(args[0]);
        String mode = args[1];
        Autopilot pilot = switch (mode) {
            case "complete" -> fly(level);
            case "crash" -> crash(level);
            case "lose" -> lose(level);
            default -> throw new IllegalArgumentException("mode must be complete, crash or lose but was " + mode);
        };
        String script = "# level " + level + ": " + DESCRIPTIONS.get(mode) + "\n"
                + "# Designed with the autopilot (game/src/test/java/spacetow/game/tools); replayed as plain input.\n"
                + InputScriptWriter.write(pilot.frames());
        for (GameEvent e : pilot.events()) {
            if (!(e instanceof GameEvent.FuelUsed)) {
                System.err.println(e);
            }
        }
        System.err.println("frames: " + pilot.frames().size());
        if (args.length > 2) {
            Files.writeString(Path.of(args[2]), script);
        } else {
            System.out.print(script);
        }
    }

    private static final Map<String, String> DESCRIPTIONS = Map.of(
            "complete", "fly in, tow the payload out past the finish line, level complete",
            "crash", "release the ship, let it fall onto the cave floor, respawn with a key press",
            "lose", "fly in, tow the payload, then drop it onto the floor (payload and ship crash), respawn");

    static GameSession session(int level) {
        return new GameSession(LevelCatalog.shipped().levels(), level - 1, 1L);
    }

    static Autopilot crash(int level) {
        Autopilot pilot = new Autopilot(session(level));
        pilot.press(new InputFrame(false, false, true, false, false), 1);
        pilot.idle(400);
        pilot.press(new InputFrame(false, false, false, false, true), 1);
        pilot.idle(50);
        return pilot;
    }

    static Autopilot lose(int level) {
        GameSession session = session(level);
        Autopilot pilot = new Autopilot(session);
        if (!flyInAndTow(pilot, session, level)) {
            return pilot;
        }
        pilot.hold(route(level, true).get(route(level, true).size() - 1).plus(0, 0.3), 150, false);
        pilot.idle(400);
        pilot.press(new InputFrame(false, false, false, false, true), 1);
        pilot.idle(50);
        return pilot;
    }

    static boolean flyInAndTow(Autopilot pilot, GameSession session, int level) {
        List<Vec2> in = route(level, true);
        for (Vec2 p : in) {
            if (!pilot.flyTo(p, 0.4, 0.4, 3000)) {
                System.err.println("failed to reach " + p);
                return false;
            }
        }
        Vec2 hover = in.get(in.size() - 1);
        pilot.hold(hover, 60, false);
        pilot.hold(hover, 5, true);
        if (!session.isTowing()) {
            System.err.println("tow failed");
            return false;
        }
        pilot.gains(0.6, 1.4, 0.5);
        return true;
    }

    static Autopilot fly(int level) {
        GameSession session = session(level);
        Autopilot pilot = new Autopilot(session);
        if (!flyInAndTow(pilot, session, level)) {
            return pilot;
        }
        List<Vec2> in = route(level, true);
        List<Vec2> out = route(level, false);
        Vec2 hover = in.get(in.size() - 1);
        pilot.hold(hover.plus(0, 0.3), 150, false);
        for (int i = 0; i < out.size() - 1; i++) {
            if (!pilot.flyTo(out.get(i), 0.5, 0.3, 4000)) {
                System.err.println("failed to reach " + out.get(i) + " while towing");
                return pilot;
            }
        }
        if (!pilot.flyUntil(out.get(out.size() - 1), GameEvent.Win.class, 4000)) {
            System.err.println("no win");
            return pilot;
        }
        pilot.flyUntil(out.get(out.size() - 1), GameEvent.LevelComplete.class, 400);
        pilot.idle(10);
        return pilot;
    }

    /** Waypoints (ship centre) going in (ending above the payload) or coming out (ending past the line). */
    static List<Vec2> route(int level, boolean in) {
        return switch (level) {
            case 1 -> in
                    ? List.of(new Vec2(-3, 1), new Vec2(-3, -5.5), new Vec2(1, -6.3), new Vec2(2, -6.4))
                    : List.of(new Vec2(-3, -6), new Vec2(-3, -1), new Vec2(-3, 3));
            case 2 -> in
                    ? List.of(new Vec2(0, -7), new Vec2(6, -7.5), new Vec2(14, -7.5), new Vec2(14, -11.4))
                    : List.of(new Vec2(14, -7.5), new Vec2(6, -7.2), new Vec2(0, -7), new Vec2(0, -2), new Vec2(0, 3));
            default -> in
                    ? List.of(new Vec2(0, -5), new Vec2(-6, -5.5), new Vec2(-11.5, -5.5), new Vec2(-11.5, -17.5),
                            new Vec2(-2, -17.5), new Vec2(8, -17.5), new Vec2(8, -19.4))
                    : List.of(new Vec2(8, -17), new Vec2(-2, -17), new Vec2(-11.5, -17), new Vec2(-11.5, -5.2),
                            new Vec2(-6, -5.2), new Vec2(0, -5), new Vec2(0, -2), new Vec2(0, 3));
        };
    }
}
