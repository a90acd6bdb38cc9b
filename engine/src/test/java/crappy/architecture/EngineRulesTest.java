package crappy.architecture;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.lang.EvaluationResult;
import org.junit.jupiter.api.Test;

/** The engine rules catch what they are there to catch, so a rule that matches nothing cannot pass unseen. */
class EngineRulesTest {
    /** Reads a property the way a test hook would. */
    static final class ReadsAProperty {
        double rate() {
            return Double.parseDouble(System.getProperty("some.rate", "0.2"));
        }
    }

    /** Reads the environment. */
    static final class ReadsTheEnvironment {
        boolean fast() {
            return System.getenv().containsKey("FAST");
        }
    }

    @Test
    void aPropertyReadOrAnEnvironmentReadIsAViolation() {
        JavaClasses classes = new ClassFileImporter().importClasses(ReadsAProperty.class, ReadsTheEnvironment.class);
        EvaluationResult result = EngineRules.NO_PROPERTIES_OR_ENVIRONMENT.evaluate(classes);
        assertTrue(result.hasViolation());
        String report = result.getFailureReport().toString();
        assertTrue(report.contains("ReadsAProperty.rate()") && report.contains("System.getProperty"), report);
        assertTrue(report.contains("ReadsTheEnvironment.fast()") && report.contains("System.getenv"), report);
    }

    @Test
    void aClassThatReadsNeitherPasses() {
        JavaClasses classes = new ClassFileImporter().importClasses(EngineRulesTest.class);
        assertFalse(EngineRules.NO_PROPERTIES_OR_ENVIRONMENT.evaluate(classes).hasViolation());
    }
}
