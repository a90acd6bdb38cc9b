package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import crappy.math.Vec2;
import java.nio.charset.StandardCharsets;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.game.GameEvent;
import spacetow.game.Layer;
import spacetow.game.Role;
import spacetow.game.TowBreak;

/**
 * Every game event type as its {@code /events} message and back. The expected texts are the bytes
 * the trace writer has always written for these events (stored goldens hold such messages and are
 * compared as exact text), with doubles chosen to need every digit, negative zero, a subnormal and
 * an exponent.
 */
class EventJsonTest {
    static Stream<Arguments> events() {
        return Stream.of(
                Arguments.of(new GameEvent.LevelStarted(0, "level1"),
                        "{\"update\":1,\"kind\":\"level_started\",\"levelId\":\"level1\"}",
                        "level_started levelId=level1"),
                Arguments.of(new GameEvent.Unfrozen(12, Role.PAYLOAD),
                        "{\"update\":13,\"kind\":\"unfrozen\",\"what\":\"payload\"}",
                        "unfrozen what=payload"),
                Arguments.of(new GameEvent.TowAttached(40, new Vec2(1.5, -0.0), new Vec2(0.1, 2.25e-300), 1.4142135623730951),
                        "{\"update\":41,\"kind\":\"tow_attached\",\"shipAnchor\":{\"x\":1.5,"
                                + "\"xBits\":\"3ff8000000000000\",\"y\":-0.0,\"yBits\":\"8000000000000000\"},"
                                + "\"payloadCenter\":{\"x\":0.1,\"xBits\":\"3fb999999999999a\",\"y\":2.25E-300,"
                                + "\"yBits\":\"01b81be3bb5811c4\"},\"length\":1.4142135623730951,"
                                + "\"lengthBits\":\"3ff6a09e667f3bcd\"}",
                        "tow_attached shipAnchor=(1.5, -0.0) payloadCenter=(0.1, 2.25E-300) length=1.4142135623730951"),
                Arguments.of(new GameEvent.TowBroken(41, TowBreak.SHIP_CRASHED),
                        "{\"update\":42,\"kind\":\"tow_broken\",\"reason\":\"ship_crashed\"}",
                        "tow_broken reason=ship_crashed"),
                Arguments.of(new GameEvent.Crash(41, Role.SHIP, new Vec2(-3.75, 1e21), Layer.FINISH_LINE),
                        "{\"update\":42,\"kind\":\"crash\",\"what\":\"ship\",\"where\":{\"x\":-3.75,"
                                + "\"xBits\":\"c00e000000000000\",\"y\":1.0E21,\"yBits\":\"444b1ae4d6e2ef50\"},"
                                + "\"hit\":\"finish_line\"}",
                        "crash what=ship where=(-3.75, 1.0E21) hit=finish_line"),
                Arguments.of(new GameEvent.DebrisSpawned(41, Role.SHIP, 6, -7046029254386353131L),
                        "{\"update\":42,\"kind\":\"debris_spawned\",\"from\":\"ship\",\"count\":6,"
                                + "\"seed\":-7046029254386353131}",
                        "debris_spawned from=ship count=6 seed=-7046029254386353131"),
                Arguments.of(new GameEvent.Respawn(90),
                        "{\"update\":91,\"kind\":\"respawn\"}",
                        "respawn"),
                Arguments.of(new GameEvent.InterludeShown(120, "cave \"mouth\""),
                        "{\"update\":121,\"kind\":\"interlude_shown\",\"id\":\"cave \\\"mouth\\\"\"}",
                        "interlude_shown id=cave \"mouth\""),
                Arguments.of(new GameEvent.Win(300, new Vec2(4.9e-324, -1.0 / 3.0)),
                        "{\"update\":301,\"kind\":\"win\",\"payloadAt\":{\"x\":4.9E-324,"
                                + "\"xBits\":\"0000000000000001\",\"y\":-0.3333333333333333,\"yBits\":\"bfd5555555555555\"}}",
                        "win payloadAt=(4.9E-324, -0.3333333333333333)"),
                Arguments.of(new GameEvent.LevelComplete(450, "level2", 12.000000000000002),
                        "{\"update\":451,\"kind\":\"level_complete\",\"levelId\":\"level2\","
                                + "\"fuelUsed\":12.000000000000002,\"fuelUsedBits\":\"4028000000000001\"}",
                        "level_complete levelId=level2 fuelUsed=12.000000000000002"),
                Arguments.of(new GameEvent.GameComplete(450),
                        "{\"update\":451,\"kind\":\"game_complete\"}",
                        "game_complete"),
                Arguments.of(new GameEvent.FuelUsed(7, 0.08, 0.56),
                        "{\"update\":8,\"kind\":\"fuel_used\",\"impulse\":0.08,"
                                + "\"impulseBits\":\"3fb47ae147ae147b\",\"total\":0.56,\"totalBits\":\"3fe1eb851eb851ec\"}",
                        "fuel_used impulse=0.08 total=0.56"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("events")
    void everyEventIsWrittenAsBeforeAndReadsBackEqual(GameEvent event, String json, String description) {
        String written = write(event);
        assertEquals(json, written);
        assertEquals(description, EventJson.describe(event));
        assertEquals(event, EventJson.read(TraceJson.parse(written.getBytes(StandardCharsets.UTF_8), "event"), "event"));
    }

    @Test
    void theSamplesCoverEveryEventType() {
        Set<String> sampled = new TreeSet<>();
        events().forEach(a -> sampled.add(a.get()[0].getClass().getName()));
        Set<String> declared = new TreeSet<>();
        for (Class<?> type : GameEvent.class.getPermittedSubclasses()) {
            declared.add(type.getName());
        }
        assertEquals(declared, sampled);
    }

    @Test
    void anUnknownKindIsRejectedNamingIt() {
        TraceFormatException e = assertThrows(TraceFormatException.class, () -> read("{\"update\":3,\"kind\":\"warp\"}"));
        assertEquals("/events message.kind: no game event has kind \"warp\"", e.getMessage());
    }

    @Test
    void aMissingFieldIsRejectedNamingIt() {
        TraceFormatException e = assertThrows(TraceFormatException.class,
                () -> read("{\"update\":3,\"kind\":\"tow_broken\"}"));
        assertEquals("/events message.reason must be a string but was missing", e.getMessage());
    }

    private static String write(GameEvent event) {
        byte[] bytes = new TraceJson.Buffer().write(g -> EventJson.write(g, event.update() + 1, event));
        return new String(bytes, StandardCharsets.UTF_8);
    }

    private static GameEvent read(String json) {
        return EventJson.read(TraceJson.parse(json.getBytes(StandardCharsets.UTF_8), "/events message"), "/events message");
    }
}
