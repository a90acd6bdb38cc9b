package crappy.dynamics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/** Bad contact settings are refused with a message naming the field, the value and the bound. */
class ContactSettingsTest {
    private static String message(Runnable r) {
        return assertThrows(IllegalArgumentException.class, r::run).getMessage();
    }

    @Test
    void badPassCountsAndTimingAreRefusedWithTheirValue() {
        assertEquals("contact velocityPasses must be >= 1 but was 0",
                message(() -> new ContactSettings(0, 2, ImpulseTiming.THIS_ITERATION)));
        assertEquals("contact velocityPasses must be >= 1 but was -3",
                message(() -> new ContactSettings(-3, 2, ImpulseTiming.NEXT_ITERATION)));
        assertEquals("contact positionPasses must be >= 0 but was -1",
                message(() -> new ContactSettings(8, -1, ImpulseTiming.THIS_ITERATION)));
        assertEquals("contact timing must not be null", message(() -> new ContactSettings(8, 3, null)));
        assertEquals("world contacts must not be null",
                message(() -> WorldConfig.DEFAULT.withContacts(null)));
    }

    @Test
    void badSoftStepConstantsAreRefusedWithTheirValue() {
        assertEquals("soft step contactHertz must be > 0 and finite but was 0.0",
                message(() -> SoftStep.ON.withContactHertz(0.0)));
        assertEquals("soft step contactHertz must be > 0 and finite but was Infinity",
                message(() -> SoftStep.ON.withContactHertz(Double.POSITIVE_INFINITY)));
        assertEquals("soft step dampingRatio must be >= 0 and finite but was -1.0",
                message(() -> SoftStep.ON.withDampingRatio(-1.0)));
        assertEquals("soft step dampingRatio must be >= 0 and finite but was NaN",
                message(() -> SoftStep.OFF.withDampingRatio(Double.NaN)));
        assertEquals("soft step pushOutSpeed must be > 0 and finite but was -3.0",
                message(() -> SoftStep.ON.withPushOutSpeed(-3.0)));
        assertEquals("contact softStep must not be null",
                message(() -> new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION, null)));
    }

    @Test
    void theSoftStepIsOffByDefaultAndTurningItOnIsNotTheDefault() {
        assertFalse(ContactSettings.DEFAULT.soft());
        assertEquals(SoftStep.OFF, ContactSettings.DEFAULT.softStep());
        ContactSettings on = ContactSettings.DEFAULT.withSoftStep(SoftStep.ON);
        assertTrue(on.soft());
        assertFalse(on.isDefault());
        assertTrue(SoftStep.ON.hasDefaultConstants());
        assertFalse(SoftStep.ON.withRelax(false).hasDefaultConstants());
        assertEquals(0.0, SoftStep.ON.withDampingRatio(0.0).dampingRatio());
    }

    @Test
    void boundaryValuesAreAccepted() {
        ContactSettings s = new ContactSettings(1, 0, ImpulseTiming.THIS_ITERATION);
        assertEquals(1, s.velocityPasses());
        assertEquals(0, s.positionPasses());
        assertFalse(s.isDefault());
    }

    @Test
    void theDefaultIsTheEngineFromTheStart() {
        assertEquals(new ContactSettings(4, 2, ImpulseTiming.NEXT_ITERATION), ContactSettings.DEFAULT);
        assertTrue(ContactSettings.DEFAULT.isDefault());
        assertEquals(ContactSettings.DEFAULT, WorldConfig.DEFAULT.contacts());
        assertEquals(ContactSettings.DEFAULT,
                new WorldConfig(WorldConfig.DEFAULT_GRAVITY, 0.02, 100, 2, Integrator.SEMI_IMPLICIT_EULER).contacts());
    }

    @Test
    void constantAccelerationFractionMatchesEachIntegrator() {
        // a constant acceleration a over H in n sub-steps: semi-implicit Euler moves a·h²·n(n+1)/2
        // = a·H²·(n+1)/(2n); improved Euler and RK4 are exact for it, ½·a·H²
        assertEquals(1.0, Integrator.SEMI_IMPLICIT_EULER.constantAccelerationFraction(1));
        assertEquals(0.75, Integrator.SEMI_IMPLICIT_EULER.constantAccelerationFraction(2));
        assertEquals(5.0 / 8.0, Integrator.SEMI_IMPLICIT_EULER.constantAccelerationFraction(4));
        assertEquals(0.5, Integrator.RK4.constantAccelerationFraction(1));
        assertEquals(0.5, Integrator.RK4.constantAccelerationFraction(4));
        assertEquals(0.5, Integrator.IMPROVED_EULER.constantAccelerationFraction(3));
    }
}
