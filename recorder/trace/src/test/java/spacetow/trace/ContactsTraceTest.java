package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ContactPoint;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputFrame;

/**
 * {@code --contacts} on the sleeping stack (boxes resting on the ground, a ball landing on one):
 * {@code /contacts} holds, for every update, exactly the engine's contact points, bit for bit,
 * with the bodies named as {@code /state} names them; recording them changes no state.
 */
class ContactsTraceTest {
    private static final long UPDATES = 150;

    @TempDir
    static Path dir;

    private static Trace with;
    private static Trace without;
    private static Path withFile;

    @BeforeAll
    static void record() throws IOException {
        RunInfo run = TraceFiles.scene("sleeping-stack.json");
        withFile = dir.resolve("with.mcap");
        Path plain = dir.resolve("without.mcap");
        Recorder.record(run, List.of(), UPDATES, RecordingOptions.defaults().withContacts(true).withFoxglove(true), withFile);
        Recorder.record(run, List.of(), UPDATES, RecordingOptions.defaults(), plain);
        with = TraceReader.read(withFile);
        without = TraceReader.read(plain);
    }

    @Test
    void everyUpdateHasTheEnginesContactPointsBitForBit() {
        assertTrue(with.hasContacts());
        assertFalse(without.hasContacts());
        assertEquals(UPDATES, with.contacts().size());
        Simulation simulation = Simulations.build(with.run());
        int points = 0;
        for (long k = 1; k <= UPDATES; k++) {
            simulation.step(InputFrame.NONE);
            List<ContactPoint> engine = simulation.contactPoints();
            List<ContactRecord> recorded = with.contacts().get(k);
            assertEquals(engine.size(), recorded.size(), "update " + k);
            for (int i = 0; i < engine.size(); i++) {
                ContactPoint p = engine.get(i);
                ContactRecord r = recorded.get(i);
                assertEquals(p.bodyA(), r.bodyA());
                assertEquals(p.bodyB(), r.bodyB());
                double[] expected = {p.x(), p.y(), p.normalX(), p.normalY(), p.separation(), p.normalImpulse(),
                    p.tangentImpulse()};
                for (ContactField field : ContactField.values()) {
                    assertEquals(Double.doubleToRawLongBits(expected[field.ordinal()]),
                            Double.doubleToRawLongBits(r.value(field)), "update " + k + " point " + i + " " + field.key());
                }
            }
            points += engine.size();
        }
        assertTrue(points > UPDATES, "the stack rests on the ground throughout: " + points + " points");
    }

    @Test
    void contactsNameTheirBodiesAsStateDoes() {
        for (Map.Entry<Long, List<ContactRecord>> entry : with.contacts().entrySet()) {
            StateRecord state = with.states().get(entry.getKey());
            for (ContactRecord r : entry.getValue()) {
                assertTrue(r.bodyA() < r.bodyB(), r.toString());
                check(state, r.bodyA(), r.roleA());
                check(state, r.bodyB(), r.roleB());
            }
        }
    }

    /** A moving body has its /state role; a static one (not in /state) still has a name. */
    private static void check(StateRecord state, int id, String role) {
        BodyRow row = state.body(id);
        if (row != null) {
            assertEquals(row.role(), role, "update " + state.update() + ", body " + id);
        } else {
            assertFalse(role.isEmpty(), "update " + state.update() + ", body " + id);
        }
    }

    @Test
    void recordingContactsChangesNoStateAndNoReplay() {
        for (long k = 1; k <= UPDATES; k++) {
            assertEquals(without.states().get(k), with.states().get(k), "update " + k);
        }
        ReplayResult replay = new Replayer(with).replay();
        assertNull(replay.divergence(), () -> replay.divergence().describe());
    }

    @Test
    void theArrowsChannelHasOneSceneUpdatePerUpdate() {
        long arrows = TraceFiles.messages(withFile).stream().filter(m -> m.channelId() == TraceChannel.FOXGLOVE_CONTACTS.id)
                .count();
        assertEquals(UPDATES, arrows);
    }

    @Test
    void formatOneCannotHoldContacts() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> RecordingOptions.defaults().withFormatVersion(TraceFormat.VERSION_1).withContacts(true));
        assertEquals("contacts are recorded only in trace format 2 but the format asked for is 1", e.getMessage());
    }
}
