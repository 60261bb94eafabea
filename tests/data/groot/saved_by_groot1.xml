<?xml version="1.0" encoding="UTF-8"?>
<root main_tree_to_execute="MainTree">
    <!-- ////////// -->
    <BehaviorTree ID="Attraction_2_500">
        <ReactiveSequence name="ReactiveSequence">
            <ReactiveFallback name="ReactiveFallback">
                <ReactiveSequence name="ReactiveSequence">
                    <Condition ID="Ifprob" arg0="{sn}" arg1="15.000" arg2="0.500" name="Ifprob"/>
                    <Action ID="Mulav" arg0="{vscr}" arg1="{vzero}" arg2="2.500" arg3="{vattr}" name="Mulav"/>
                </ReactiveSequence>
                <Action ID="Movcv" arg0="{vscr}" arg1="0" name="Movcv"/>
            </ReactiveFallback>
            <Action ID="Mulav" arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}" name="Mulav"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="Attraction_m1_250">
        <ReactiveSequence name="ReactiveSequence">
            <ReactiveFallback name="ReactiveFallback">
                <ReactiveSequence name="ReactiveSequence">
                    <Condition ID="Ifprob" arg0="{sn}" arg1="15.000" arg2="0.500" name="Ifprob"/>
                    <Action ID="Mulav" arg0="{vscr}" arg1="{vzero}" arg2="-1.250" arg3="{vattr}" name="Mulav"/>
                </ReactiveSequence>
                <Action ID="Movcv" arg0="{vscr}" arg1="0" name="Movcv"/>
            </ReactiveFallback>
            <Action ID="Mulav" arg0="{vvote}" arg1="{vscr}" arg2="-5.000" arg3="{vprox}" name="Mulav"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="Avoidance">
        <ReactiveSequence name="ReactiveSequence">
            <Action ID="Mulav" arg0="{vscr}" arg1="{vzero}" arg2="0.500" arg3="{vprox}" name="Mulav"/>
            <Condition ID="Ifsect" arg0="{vscr}" arg1="0" arg2="127" name="Ifsect"/>
            <Action ID="Mulav" arg0="{vvote}" arg1="{vzero}" arg2="-5.000" arg3="{vprox}" name="Mulav"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="FixedProbability_1_000">
        <Condition ID="Ifprob" arg0="{szero}" arg1="-0.250" arg2="1.000" name="Ifprob"/>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="MainTree">
        <ReactiveFallback name="top">
            <SubTree ID="Avoidance" __shared_blackboard="true" name="Avoidance"/>
            <ReactiveSequence name="ReactiveSequence">
                <SubTree ID="Porter_1_000" __shared_blackboard="true" name="Porter_1_000"/>
                <Decorator ID="Repeati" arg0="3" name="Repeati">
                    <Action ID="Mulav" arg0="{vvote}" arg1="{vlift}" arg2="-5.000" arg3="{vprox}" name="Mulav"/>
                </Decorator>
            </ReactiveSequence>
            <SubTree ID="Search" __shared_blackboard="true" name="search"/>
        </ReactiveFallback>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="NeighbourCount_m1_500_2_000">
        <Condition ID="Ifprob" arg0="{sn}" arg1="-1.500" arg2="2.000" name="Ifprob"/>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="Porter_1_000">
        <ReactiveSequence name="ReactiveSequence">
            <Inverter name="Inverter">
                <Condition ID="Ifsect" arg0="{vlift}" arg1="0" arg2="0" name="Ifsect"/>
            </Inverter>
            <Condition ID="Ifprob" arg0="{sp}" arg1="15.000" arg2="0.500" name="Ifprob"/>
            <SubTree ID="FixedProbability_1_000" __shared_blackboard="true" name="FixedProbability_1_000"/>
        </ReactiveSequence>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="Search">
        <Sequence name="Sequence">
            <Condition ID="Ifsect" arg0="{vattr}" arg1="0" arg2="64" name="Ifsect"/>
            <SubTree ID="Attraction_2_500" __shared_blackboard="true" name="towards &amp; with"/>
            <SubTree ID="Attraction_m1_250" __shared_blackboard="true" name="Attraction_m1_250"/>
            <Inverter name="Inverter">
                <SubTree ID="NeighbourCount_m1_500_2_000" __shared_blackboard="true" name="NeighbourCount_m1_500_2_000"/>
            </Inverter>
            <SubTree ID="Attraction_2_500" __shared_blackboard="true" name="Attraction_2_500"/>
            <AlwaysSuccess name="AlwaysSuccess"/>
        </Sequence>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <SubTree ID="Attraction_2_500">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
        <SubTree ID="Attraction_m1_250">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
        <SubTree ID="Avoidance">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
        <SubTree ID="FixedProbability_1_000">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
        <Condition ID="Ifprob">
            <input_port name="arg0" type="double">s1: scalar entry read (S)</input_port>
            <input_port name="arg1" type="double">k: steepness (fx53)</input_port>
            <input_port name="arg2" type="double">l: centre (fx53)</input_port>
        </Condition>
        <Condition ID="Ifsect">
            <input_port name="arg0" type="Vector">s1: vector entry read (V)</input_port>
            <input_port name="arg1" type="int">i: sector centre pi*i/128 (angle8)</input_port>
            <input_port name="arg2" type="int">j: sector half-width pi*|j|/256 (i8)</input_port>
        </Condition>
        <Action ID="Movcv">
            <output_port name="arg0" type="Vector">d: vector entry written (V!)</output_port>
            <input_port name="arg1" type="int">i: direction pi*i/128 (angle8)</input_port>
        </Action>
        <Action ID="Mulav">
            <output_port name="arg0" type="Vector">d: vector entry written (V!)</output_port>
            <input_port name="arg1" type="Vector">s1: vector entry read (V)</input_port>
            <input_port name="arg2" type="double">f: real factor (f32)</input_port>
            <input_port name="arg3" type="Vector">s2: vector entry read (V)</input_port>
        </Action>
        <SubTree ID="NeighbourCount_m1_500_2_000">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
        <SubTree ID="Porter_1_000">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
        <Decorator ID="Repeati">
            <input_port name="arg0" type="int">n: number of child successes (n100)</input_port>
        </Decorator>
        <SubTree ID="Search">
            <inout_port name="__shared_blackboard"/>
        </SubTree>
    </TreeNodesModel>
    <!-- ////////// -->
</root>
