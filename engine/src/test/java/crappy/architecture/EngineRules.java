package crappy.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.lang.ArchRule;

/** Rules of {@link EngineBoundariesTest} that a test also checks against a class breaking them. */
final class EngineRules {
    /**
     * A world's behaviour is its configuration and its inputs: nothing in the engine reads a system
     * property or an environment variable, which would change a run without showing in its
     * configuration (or in a trace of it). The boxed types' getters read system properties too.
     */
    static final ArchRule NO_PROPERTIES_OR_ENVIRONMENT = noClasses().that().resideInAPackage("crappy..")
            .should().callMethod(System.class, "getProperty", String.class)
            .orShould().callMethod(System.class, "getProperty", String.class, String.class)
            .orShould().callMethod(System.class, "getProperties")
            .orShould().callMethod(System.class, "getenv", String.class)
            .orShould().callMethod(System.class, "getenv")
            .orShould().callMethod(Integer.class, "getInteger", String.class)
            .orShould().callMethod(Integer.class, "getInteger", String.class, int.class)
            .orShould().callMethod(Integer.class, "getInteger", String.class, Integer.class)
            .orShould().callMethod(Long.class, "getLong", String.class)
            .orShould().callMethod(Long.class, "getLong", String.class, long.class)
            .orShould().callMethod(Long.class, "getLong", String.class, Long.class)
            .orShould().callMethod(Boolean.class, "getBoolean", String.class)
            .because("behaviour is switched by configuration, never by the process's properties or environment");

    private EngineRules() {
    }
}
