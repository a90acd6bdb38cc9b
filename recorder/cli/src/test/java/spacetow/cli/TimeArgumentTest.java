package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TimeArgumentTest {
    @Test
    void aBareNumberCountsUpdatesAndAUnitIsSimulatedTime() {
        assertFalse(TimeArgument.parse("--from", "600").hasUnit());
        assertEquals(600, TimeArgument.parse("--from", "600").update(0.02));
        assertEquals(600, TimeArgument.parse("--from", "12s").update(0.02), "12 s at 50 Hz ends update 600");
        assertEquals(601, TimeArgument.parse("--from", "12.01s").update(0.02), "the first update ending after it");
        assertEquals(30, TimeArgument.parse("--from", "500MS").update(1.0 / 60), "case does not matter");
        assertTrue(TimeArgument.parse("--from", "1s").hasUnit());
    }

    @Test
    void unitsConvertExactlyToNanoseconds() {
        assertEquals(100_000_000L, TimeArgument.parseTime("--start", "0.1s").nanoseconds());
        assertEquals(250_000_000L, TimeArgument.parseTime("--start", "250ms").nanoseconds());
        assertEquals(1_500_000L, TimeArgument.parseTime("--start", "1500us").nanoseconds());
        assertEquals(40L, TimeArgument.parseTime("--start", "40ns").nanoseconds());
    }

    @Test
    void anythingElseIsOneLineNamingTheForms() {
        assertEquals("--from must be a whole number of updates (600) or a time with a unit (12s, 250ms, 1500us, 40ns)"
                + " but was '1.5'", assertThrows(UserInputException.class, () -> TimeArgument.parse("--from", "1.5"))
                        .getMessage());
        assertThrows(UserInputException.class, () -> TimeArgument.parse("--from", "-3"));
        assertThrows(UserInputException.class, () -> TimeArgument.parse("--from", "12 min"));
        assertEquals("--start must be a time with a unit (1.5s, 250ms, 1500us, 40ns) but was '12'",
                assertThrows(UserInputException.class, () -> TimeArgument.parseTime("--start", "12")).getMessage());
    }
}
